// A TurtleBot-like drive: straight runs at constant speed and turns in place,
// sampled at the LiDAR's scan rate.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace esoc::sim {

struct Drive {
  double speed_mps = 0.25;        // TurtleBot2 cruise
  double turn_rate_radps = 0.6;
  double scan_rate_hz = 10.0;     // RS-16 at 600 rpm
  double sensor_height_m = 0.40;  // above the floor
  double mount_pitch_deg = 0.0;   // sensor tilt on its mount (positive: looking down)
  double mount_roll_deg = 0.0;
  double spin_deg = 0.0;          // turned in place at each corner beyond its 90 degrees
};

// One loop round the rectangle (1.5, 1.5) - (5.5, 3.5), counter-clockwise,
// turning 90 degrees (and `spin_deg` more) in place at each corner, back to
// the start.
std::vector<Pose3> loop_around_table(const Drive& drive);

// The pose at a fractional place `at` in `poses` (sampled evenly in time):
// interpolated between the two neighbours, extrapolated from the last two
// beyond either end. Needs two poses, or one for an integral `at`.
Pose3 pose_between(const std::vector<Pose3>& poses, double at);

}  // namespace esoc::sim
