// A serialized message as a bag or a publisher hands it over: the first
// byte picks PointCloud2, Odometry, Imu or TFMessage; the rest is the
// message. Checked (ros/serialized_check), deserialized by roscpp, then
// decoded as the bag source and the node decode it.
#include <ros/serialization.h>
#include <tf2_msgs/TFMessage.h>

#include <exception>
#include <vector>

#include "ros_messages.hpp"
#include "serialized_check.hpp"

namespace {

template <class Message>
Message deserialized(const std::uint8_t* data, std::size_t size) {
  Message m;
  ros::serialization::IStream in(const_cast<std::uint8_t*>(data), static_cast<std::uint32_t>(size));
  ros::serialization::deserialize(in, m);
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t* m = data + 1;
  const std::size_t n = size - 1;
  try {
    switch (data[0] % 4) {
      case 0: {
        esoc::ros1::check_serialized_cloud(m, n);
        std::vector<float> xyz;
        esoc::ros1::decode_cloud(deserialized<sensor_msgs::PointCloud2>(m, n), xyz);
        break;
      }
      case 1:
        esoc::ros1::check_serialized_odometry(m, n);
        esoc::ros1::pose_of(deserialized<nav_msgs::Odometry>(m, n).pose.pose);
        break;
      case 2:
        esoc::ros1::check_serialized_imu(m, n);
        esoc::ros1::orientation_of(deserialized<sensor_msgs::Imu>(m, n));
        break;
      default:
        esoc::ros1::check_serialized_tf(m, n);
        for (const auto& t : deserialized<tf2_msgs::TFMessage>(m, n).transforms) esoc::ros1::pose_of(t.transform);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
