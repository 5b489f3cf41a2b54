// The ROS 2 messages a mapping run is written as (ros2/run_mcap), encoded
// as CDR, and the ros2msg schema text of each (its definition followed by
// those it uses, as rosbag2 stores them): sensor_msgs/msg/PointCloud2,
// nav_msgs/msg/Path, geometry_msgs/msg/PoseStamped, tf2_msgs/msg/TFMessage,
// diagnostic_msgs/msg/DiagnosticArray.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.hpp"

namespace esoc::ros2 {

struct Stamp {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
Stamp stamp_of(double seconds);  // seconds >= 0

// The schema text of `type` (one of the five above); throws for another.
std::string schema_text(const std::string& type);

// Packed xyz as float32 x, y, z.
std::vector<std::uint8_t> cloud_cdr(const std::vector<float>& xyz, Stamp stamp, const std::string& frame);
std::vector<std::uint8_t> pose_stamped_cdr(const Pose3& pose, Stamp stamp, const std::string& frame);
std::vector<std::uint8_t> path_cdr(const std::vector<std::pair<Stamp, Pose3>>& poses, Stamp stamp,
                                   const std::string& frame);
std::vector<std::uint8_t> tf_cdr(const Pose3& parent_T_child, Stamp stamp, const std::string& parent,
                                 const std::string& child);

struct DiagnosticStatus {
  std::uint8_t level = 0;  // OK 0, WARN 1, ERROR 2, STALE 3
  std::string name, message, hardware_id;
  std::vector<std::pair<std::string, std::string>> values;
};
std::vector<std::uint8_t> diagnostics_cdr(const std::vector<DiagnosticStatus>& status, Stamp stamp);

}  // namespace esoc::ros2
