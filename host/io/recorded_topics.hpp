// A recording's topics (a ROS 1 bag's or a rosbag2's), picked and named the
// same way for both: the topic of a type to read, given or found alone, and
// how every error and log line names one of its messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace esoc {

// topic -> its type, in the recording's own spelling ("sensor_msgs/PointCloud2"
// in ROS 1, "sensor_msgs/msg/PointCloud2" in ROS 2).
using TopicTypes = std::map<std::string, std::string>;

// "\n  TOPIC [TYPE]" per topic, or " (none)".
std::string topic_listing(const TopicTypes& topics);

// The topic of `type` to read: `given` (which must have that type), else the
// only one; empty when there is none and `optional`. Throws naming
// `recording`, `flag` and listing the topics when none can be picked.
std::string pick_topic(const TopicTypes& topics, const std::string& given, const std::string& type,
                       const char* flag, bool optional, bool odometry, const std::string& recording);

// "TOPIC message N (stamp S.NNNNNNNNN)".
std::string message_name(const std::string& topic, std::size_t index, std::int64_t sec, std::uint32_t nsec);

}  // namespace esoc
