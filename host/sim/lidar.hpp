// A simulated spinning LiDAR: beams at evenly spaced elevations, a fixed
// number of azimuth steps over 360 degrees per scan. The defaults are the
// robot's RoboSense RS-16: 16 beams from -15 to +15 degrees in 2 degree
// steps, 1800 azimuth steps (0.2 degrees).
#pragma once

#include <random>
#include <vector>

#include "core/pose.hpp"
#include "sim/world.hpp"

namespace esoc::sim {

struct Lidar {
  int beams = 16;
  double lowest_deg = -15.0, step_deg = 2.0;
  int azimuth_steps = 1800;
  double max_range_m = 150.0;   // RS-16 datasheet
  double range_noise_m = 0.0;   // standard deviation, Gaussian
  // The beams fire this far above the elevations the sensor reports its
  // points at (an intrinsic calibration error, as KITTI's HDL-64E has).
  double elevation_error_deg = 0.0;
  // The platform's own body, in the LiDAR frame: beams that meet it return
  // there, moving with the sensor (a car's roof and bonnet).
  std::vector<Box> body;
};

// A car's 64-beam LiDAR (the street recordings' kind, a Velodyne HDL-64E's
// field): 64 beams from -24.8 to +2 degrees, 2000 azimuth steps (0.18
// degrees, its step at 10 Hz), 120 m range.
Lidar sixty_four_beams();

// The body of a car under a roof LiDAR 1.73 m above the road: the roof
// 0.35 m below the sensor from 1.2 m behind it to 0.8 m ahead, the bonnet
// 0.85 m below it to 2.3 m ahead, 1.6 m wide. Its returns lie 0.4-2.5 m
// from the sensor.
std::vector<Box> car_body();

// The sensor's pose (world_T_lidar) over one sweep: where it is as it fires
// its first azimuth step and its last. A sensor that stands still, or one
// whose sweep takes no time, has the two equal.
struct Sweep {
  Pose3 first = Pose3::Identity(), last = Pose3::Identity();
};

// One scan, packed xyz in the LiDAR frame of the pose the sensor has as it
// fires each azimuth step (so a moving sensor's scan is smeared over its
// sweep); rays with no return within range are omitted. The azimuth steps
// run counter-clockwise from the x axis, and the points are in firing order.
// Other things that move (with_traffic) stand still within a sweep.
std::vector<float> scan(const World& world, const Sweep& sweep, const Lidar& sensor, std::mt19937_64& rng);
inline std::vector<float> scan(const World& world, const Pose3& pose, const Lidar& sensor, std::mt19937_64& rng) {
  return scan(world, Sweep{pose, pose}, sensor, rng);
}

}  // namespace esoc::sim
