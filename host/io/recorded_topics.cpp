#include "io/recorded_topics.hpp"

#include <cinttypes>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace esoc {

std::string topic_listing(const TopicTypes& topics) {
  std::string s;
  for (const auto& [topic, type] : topics) s += "\n  " + topic + " [" + type + "]";
  return s.empty() ? " (none)" : s;
}

std::string pick_topic(const TopicTypes& topics, const std::string& given, const std::string& type,
                       const char* flag, bool optional, bool odometry, const std::string& recording) {
  if (!given.empty()) {
    const auto t = topics.find(given);
    if (t == topics.end())
      throw std::runtime_error(recording + ": no topic " + given + " (" + flag + "); its topics:" +
                               topic_listing(topics));
    if (t->second != type)
      throw std::runtime_error(recording + ": topic " + given + " is " + t->second + ", expected " + type);
    return given;
  }
  std::vector<std::string> found;
  for (const auto& [topic, t] : topics)
    if (t == type) found.push_back(topic);
  if (found.size() == 1) return found[0];
  if (found.empty() && optional) return "";
  throw std::runtime_error(recording + ": " + std::to_string(found.size()) + " topics of " + type + "; give " +
                           flag +
                           (found.empty() && odometry ? " (without registration every scan needs an odometry pose)"
                                                      : "") +
                           ". Its topics:" + topic_listing(topics));
}

std::string message_name(const std::string& topic, std::size_t index, std::int64_t sec, std::uint32_t nsec) {
  char s[48];
  std::snprintf(s, sizeof(s), "%" PRId64 ".%09" PRIu32, sec, nsec);
  return topic + " message " + std::to_string(index) + " (stamp " + s + ")";
}

}  // namespace esoc
