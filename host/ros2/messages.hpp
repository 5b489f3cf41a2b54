// The ROS 2 messages esoc-lam reads, decoded from CDR (ros2/cdr) into plain
// values: sensor_msgs/msg/PointCloud2, nav_msgs/msg/Odometry,
// sensor_msgs/msg/Imu and tf2_msgs/msg/TFMessage, the fields the mapping
// uses and the ones it skips over. Each decoder throws
// std::invalid_argument naming the field that is short or malformed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/cloud_layout.hpp"

namespace esoc::ros2 {

inline const char* const kCloudType = "sensor_msgs/msg/PointCloud2";
inline const char* const kOdometryType = "nav_msgs/msg/Odometry";
inline const char* const kImuType = "sensor_msgs/msg/Imu";
inline const char* const kTfType = "tf2_msgs/msg/TFMessage";

struct Header {
  std::int32_t sec = 0;  // builtin_interfaces/Time
  std::uint32_t nanosec = 0;
  std::string frame_id;
  double seconds() const { return sec + 1e-9 * nanosec; }
};

struct PoseValues {  // a position (or translation) and a quaternion, unchecked
  double x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 1;
};

struct Cloud {
  Header header;
  CloudLayout layout;
  const std::uint8_t* data = nullptr;  // into the message's bytes
  std::size_t size = 0;
};

struct Odometry {
  Header header;
  std::string child_frame_id;
  PoseValues pose;
};

struct Imu {
  Header header;
  PoseValues orientation;  // x, y, z unused
};

struct Transform {
  Header header;
  std::string child_frame_id;
  PoseValues transform;
};

// Each reads the header first, so that a later field's error can name the
// message's stamp: `header` is filled as far as it was read.
Cloud decode_cloud(const std::uint8_t* data, std::size_t size, Header& header);
Odometry decode_odometry(const std::uint8_t* data, std::size_t size, Header& header);
Imu decode_imu(const std::uint8_t* data, std::size_t size, Header& header);
// A TFMessage has no header of its own: `header` is the first transform's.
std::vector<Transform> decode_tf(const std::uint8_t* data, std::size_t size, Header& header);

}  // namespace esoc::ros2
