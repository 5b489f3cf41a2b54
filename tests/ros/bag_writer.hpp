// Writes test bags through the rosbag C++ API: scans as PointCloud2 in a
// chosen layout, the robot's odometry at a chosen rate, the LiDAR's mount
// in /tf_static, and, optionally, an IMU heading.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <sensor_msgs/PointCloud2.h>

#include "core/pose.hpp"

namespace esoc::test {

struct BagScan {
  double time = 0;          // seconds (> 0)
  std::vector<float> xyz;   // LiDAR frame
  Pose3 pose;               // the LiDAR's pose in odom
};

struct BagWriting {
  bool float64 = false;     // x, y, z as float64
  bool extra_fields = true; // intensity before x, ring after z
  bool organised = false;   // two rows, each padded past width x point_step
  bool big_endian = false;
  // 0: one odometry message at each cloud's stamp; else this rate, from
  // `odom_offset_s` before the first cloud to past the last.
  double odom_rate_hz = 0, odom_offset_s = 0;
  // Odometry only at stamps within [odom_begin, odom_end].
  double odom_begin = -1e300, odom_end = 1e300;
  Pose3 mount = Pose3::Identity();  // base_link -> rslidar, in /tf_static
  bool imu = false;                 // an IMU at the odometry's stamps with the true heading
  double odom_yaw_bias_deg_per_s = 0;  // the odometry's heading drifts by this (the IMU's does not)
  std::string cloud_topic = "/rslidar_points", odom_topic = "/odom", imu_topic = "/imu";
  std::string compression = "none";  // of the bag's chunks: none, bz2 or lz4
  // Applied to each cloud message before it is written (malformed inputs).
  std::function<void(std::size_t, sensor_msgs::PointCloud2&)> edit_cloud;
};

// The scans' poses at `time`, interpolated piecewise linearly (translation,
// and yaw about z: the simulator's poses are level) between the two scans
// around it; clamped outside them.
Pose3 pose_between_scans(const std::vector<BagScan>& scans, double time);

void write_bag(const std::string& path, const std::vector<BagScan>& scans, const BagWriting& w);

// The scans of a folder sequence, stamped `t0` + its times.
std::vector<BagScan> scans_of_folder(const std::string& dir, double t0);

}  // namespace esoc::test
