// A rosbag2 MCAP file (the storage of ROS 2 Iron and after) as a Storage:
// its channels' topics, schema names as types, messages in file order.
#pragma once

#include <memory>

#include "ros2/storage.hpp"

namespace esoc::ros2 {

std::unique_ptr<Storage> open_mcap(const std::string& path);

}  // namespace esoc::ros2
