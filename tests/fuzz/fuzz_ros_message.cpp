// A serialized message as a bag or a publisher hands it over: the first
// byte picks PointCloud2, Odometry, Imu or TFMessage; the rest is the
// message. Checked and deserialized (ros/serialized_message), then
// decoded, as the bag source and the node do.
#include <tf2_msgs/TFMessage.h>

#include <exception>
#include <vector>

#include "ros/ros_messages.hpp"
#include "ros/serialized_check.hpp"
#include "ros/serialized_message.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace esoc::ros1;
  const std::vector<std::uint8_t> m(data + 1, data + size);
  try {
    header_stamp(m);  // how the node names a message it cannot read
    switch (data[0] % 4) {
      case 0: {
        std::vector<float> xyz;
        decode_cloud(deserialize_checked<sensor_msgs::PointCloud2>(m, check_serialized_cloud), xyz);
        break;
      }
      case 1:
        pose_of(deserialize_checked<nav_msgs::Odometry>(m, check_serialized_odometry).pose.pose);
        break;
      case 2:
        orientation_of(deserialize_checked<sensor_msgs::Imu>(m, check_serialized_imu));
        break;
      default:
        for (const auto& t : deserialize_checked<tf2_msgs::TFMessage>(m, check_serialized_tf).transforms)
          pose_of(t.transform);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
