// A rosbag2 SQLite file (.db3, the storage of ROS 2 Humble and before): the
// topics table (name, type, serialization format) and the messages table
// (topic, receive time, CDR bytes), read through SQLite opened read-only and
// immutable (no journal, no lock files beside a recording), messages in
// receive-time order as rosbag2 plays them.
#pragma once

#include <memory>

#include "ros2/storage.hpp"

namespace esoc::ros2 {

std::unique_ptr<Storage> open_sqlite(const std::string& path);

}  // namespace esoc::ros2
