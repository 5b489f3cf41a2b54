// One file of a rosbag2 recording, whichever its storage (MCAP or SQLite):
// its topics and their messages in the order the recording holds them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace esoc::ros2 {

struct TopicInfo {
  std::string name, type, encoding;  // type as "sensor_msgs/msg/PointCloud2", encoding "cdr"
};

struct StoredMessage {
  const std::string* topic = nullptr;
  std::uint64_t log_time = 0;          // ns, when the recorder received it
  const std::uint8_t* data = nullptr;  // valid until the next call
  std::size_t size = 0;
};

class Storage {
 public:
  virtual ~Storage() = default;
  virtual const std::string& path() const = 0;
  virtual const std::vector<TopicInfo>& topics() const = 0;
  // The messages on `topics` from the first, in order.
  virtual void start(const std::set<std::string>& topics) = 0;
  virtual bool next(StoredMessage& message) = 0;
  // How many messages `topic` has, when the file says without a read.
  virtual std::optional<std::size_t> count(const std::string& topic) const = 0;
};

}  // namespace esoc::ros2
