// Wheel and gyro odometry with the errors of a real TurtleBot: the pose a
// robot believes it has, dead-reckoned from noisy increments of the true one.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose.hpp"

namespace esoc::sim {

struct OdometryErrors {
  double wheel_scale = 0.0;      // relative error of travelled distance (0.02 = 2 %)
  double gyro_scale = 0.0;       // relative error of measured turns
  double gyro_walk = 0.0;        // gyro bias random walk, rad/s per sqrt(s)
  double scan_period_s = 0.1;    // time between poses

  bool any() const { return wheel_scale != 0 || gyro_scale != 0 || gyro_walk != 0; }
};

// The believed poses for the true planar poses `truth` (same height and
// mounting); equal to `truth` when there are no errors. Deterministic for a seed.
std::vector<Pose3> dead_reckon(const std::vector<Pose3>& truth, const OdometryErrors& errors, std::uint64_t seed);

}  // namespace esoc::sim
