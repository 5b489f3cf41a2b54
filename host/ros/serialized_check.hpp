// A serialized message's lengths checked before roscpp deserializes it.
// ros::serialization resizes a vector to the length read from the message
// before it checks that the bytes are there: a flipped length in a bag's
// PointCloud2 makes a 4 GB allocation (or, for its fields, 160 GB), not an
// error. These walk the message types the bag source reads, field by field
// as their .msg files lay them out, and throw std::invalid_argument naming
// the field whose length runs past the message's end.
#pragma once

#include <cstddef>
#include <cstdint>

namespace esoc::ros1 {

void check_serialized_cloud(const std::uint8_t* data, std::size_t size);     // sensor_msgs/PointCloud2
void check_serialized_odometry(const std::uint8_t* data, std::size_t size);  // nav_msgs/Odometry
void check_serialized_imu(const std::uint8_t* data, std::size_t size);       // sensor_msgs/Imu
void check_serialized_tf(const std::uint8_t* data, std::size_t size);        // tf2_msgs/TFMessage

}  // namespace esoc::ros1
