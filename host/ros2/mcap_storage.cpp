#include "ros2/mcap_storage.hpp"

#include <map>
#include <stdexcept>

#include "ros2/mcap_reader.hpp"

namespace esoc::ros2 {
namespace {

class McapStorage final : public Storage {
 public:
  explicit McapStorage(const std::string& path) : reader_(path) {
    for (const auto& [id, c] : reader_.channels()) {
      const auto known = types_.find(c.topic);
      if (known == types_.end()) {
        types_[c.topic] = c.schema_name;
        topics_.push_back({c.topic, c.schema_name, c.message_encoding});
      } else if (known->second != c.schema_name) {
        throw std::runtime_error(path + ": topic " + c.topic + " has channels of two types, " + known->second +
                                 " and " + c.schema_name);
      }
      ids_[c.topic].insert(id);
      topic_of_[id] = c.topic;
    }
  }

  const std::string& path() const override { return reader_.path(); }
  const std::vector<TopicInfo>& topics() const override { return topics_; }

  void start(const std::set<std::string>& topics) override {
    std::set<std::uint16_t> wanted;
    for (const std::string& t : topics)
      if (const auto ids = ids_.find(t); ids != ids_.end()) wanted.insert(ids->second.begin(), ids->second.end());
    none_ = wanted.empty();
    reader_.start(wanted);
  }

  bool next(StoredMessage& m) override {
    RawMessage raw;
    if (none_ || !reader_.next(raw)) return false;
    m.topic = &topic_of_.at(raw.channel);
    m.log_time = raw.log_time;
    m.data = raw.data;
    m.size = raw.size;
    return true;
  }

  std::optional<std::size_t> count(const std::string&) const override { return std::nullopt; }

 private:
  McapReader reader_;
  std::vector<TopicInfo> topics_;
  std::map<std::string, std::string> types_;
  std::map<std::string, std::set<std::uint16_t>> ids_;
  std::map<std::uint16_t, std::string> topic_of_;
  bool none_ = false;
};

}  // namespace

std::unique_ptr<Storage> open_mcap(const std::string& path) { return std::make_unique<McapStorage>(path); }

}  // namespace esoc::ros2
