// A mapping run as a ROS 2 MCAP (map --mcap FILE), for Foxglove and
// `ros2 bag play`, on the topics the live node publishes: the map as
// sensor_msgs/msg/PointCloud2 on /esoc_lam/map (odom, at each snapshot and
// at the end), each scan's pose as geometry_msgs/msg/PoseStamped on
// /esoc_lam/pose and as odom -> esoc_lidar on /tf, the trajectory as
// nav_msgs/msg/Path on /esoc_lam/path (at the end), and each scan's record
// as diagnostic_msgs/msg/DiagnosticArray on /diagnostics. Messages are
// stamped (and logged) at the scans' times.
#pragma once

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/pipeline.hpp"

namespace esoc::ros2 {

class McapWriter;

class McapRun {
 public:
  // `hardware`: the backend's device, the diagnostics' hardware_id.
  McapRun(std::ostream& out, std::string hardware);
  ~McapRun();

  // `time_s`: the scan's time (>= 0).
  void add_scan(double time_s, const ScanRecord& r);
  void add_map(double time_s, const std::vector<float>& world_xyz);
  // The path (at the last scan's time) and the file's summary.
  void finish();

 private:
  std::unique_ptr<McapWriter> writer_;
  std::string hardware_;
  std::uint16_t map_, pose_, path_, tf_, diagnostics_;
  std::vector<std::pair<double, Pose3>> poses_;
};

}  // namespace esoc::ros2
