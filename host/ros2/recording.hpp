// A rosbag2 recording, however it is given: a folder with metadata.yaml
// (its files in the order it lists them), a folder without one (a recording
// whose recorder was killed before writing it: its .mcap or .db3 files in
// split order), or one .mcap or .db3 file. Its topics and their messages,
// file after file.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/recorded_topics.hpp"
#include "ros2/storage.hpp"

namespace esoc::ros2 {

// True when `path` is a folder or starts like an MCAP or SQLite file: a
// rosbag2 recording rather than a ROS 1 bag.
bool is_rosbag2(const std::string& path);

class Recording {
 public:
  // Opens every file and reads their topics; throws naming the path and
  // what is wrong (no recording there, a file missing, types that differ).
  explicit Recording(const std::string& path);
  ~Recording();

  const std::string& path() const { return path_; }
  const TopicTypes& topics() const { return types_; }
  // The serialization format of `topic` ("cdr").
  const std::string& encoding(const std::string& topic) const { return encodings_.at(topic); }
  // How many messages `topic` has, when the metadata or the storage says.
  std::optional<std::size_t> count(const std::string& topic) const;

  // The messages on `topics` from the first file's first, in order.
  void start(const std::set<std::string>& topics);
  bool next(StoredMessage& message);
  // The file the last message came from.
  const std::string& file() const;

 private:
  std::string path_;
  std::vector<std::unique_ptr<Storage>> files_;
  TopicTypes types_;
  std::map<std::string, std::string> encodings_;
  std::map<std::string, std::size_t> counts_;  // from metadata.yaml
  std::set<std::string> wanted_;
  std::size_t at_ = 0;
};

}  // namespace esoc::ros2
