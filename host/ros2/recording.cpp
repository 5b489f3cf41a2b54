#include "ros2/recording.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "ros2/mcap_format.hpp"
#include "ros2/mcap_storage.hpp"
#include "ros2/sqlite_storage.hpp"

namespace esoc::ros2 {
namespace {

namespace fs = std::filesystem;

constexpr char kSqliteMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f', 'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};

enum class Kind { Mcap, Sqlite, Other };

Kind kind_of(const std::string& path) {
  std::error_code e;
  if (!fs::is_regular_file(path, e)) return Kind::Other;  // a FIFO is not opened (it would block)
  char head[16] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(head, sizeof(head));
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n >= sizeof(mcap::kMagic) && std::memcmp(head, mcap::kMagic, sizeof(mcap::kMagic)) == 0) return Kind::Mcap;
  if (n == sizeof(head) && std::memcmp(head, kSqliteMagic, sizeof(head)) == 0) return Kind::Sqlite;
  return Kind::Other;
}

std::unique_ptr<Storage> open_file(const std::string& path, const std::string& storage) {
  const Kind k = kind_of(path);
  if (k == Kind::Mcap && storage != "sqlite3") return open_mcap(path);
  if (k == Kind::Sqlite && storage != "mcap") return open_sqlite(path);
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": cannot read: not a regular file");
  throw std::runtime_error(path + ": not " +
                           (storage == "mcap"      ? std::string("an MCAP file")
                            : storage == "sqlite3" ? std::string("a SQLite file")
                                                   : std::string("an MCAP or SQLite file")) +
                           " (its first bytes say otherwise)");
}

// A split file's number: the digits after the last '_' of its stem ("rec_12.mcap"), else 0.
std::size_t split_number(const fs::path& p) {
  const std::string stem = p.stem().string();
  const auto u = stem.rfind('_');
  if (u == std::string::npos || u + 1 == stem.size()) return 0;
  std::size_t n = 0;
  for (std::size_t i = u + 1; i < stem.size(); ++i) {
    if (stem[i] < '0' || stem[i] > '9') return 0;
    n = n * 10 + std::size_t(stem[i] - '0');
  }
  return n;
}

}  // namespace

bool is_rosbag2(const std::string& path) {
  if (fs::is_directory(path)) return true;
  return kind_of(path) != Kind::Other;
}

Recording::Recording(const std::string& path) : path_(path) {
  if (!fs::is_directory(path)) {
    files_.push_back(open_file(path, ""));
  } else if (const fs::path meta = fs::path(path) / "metadata.yaml"; fs::exists(meta)) {
    YAML::Node info;
    try {
      info = YAML::LoadFile(meta.string())["rosbag2_bagfile_information"];
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(meta.string() + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    try {
      if (!info || !info.IsMap())
        throw std::runtime_error("no rosbag2_bagfile_information map, expected rosbag2's metadata");
      const std::string storage = info["storage_identifier"] ? info["storage_identifier"].as<std::string>() : "";
      if (storage != "sqlite3" && storage != "mcap")
        throw std::runtime_error("storage_identifier \"" + storage + "\", expected sqlite3 or mcap");
      const std::string compression =
          info["compression_format"] ? info["compression_format"].as<std::string>() : "";
      if (!compression.empty())
        throw std::runtime_error("compression_format \"" + compression +
                                 "\" (whole files or messages compressed by rosbag2) is not read; expected none "
                                 "(`ros2 bag convert` writes an uncompressed copy; MCAP's own chunk compression is read)");
      const YAML::Node files = info["relative_file_paths"];
      if (!files || !files.IsSequence() || files.size() == 0)
        throw std::runtime_error("relative_file_paths is not a list of files");
      for (const YAML::Node& f : files) {
        const fs::path p = fs::path(path) / f.as<std::string>();
        files_.push_back(open_file(p.string(), storage));
      }
      if (const YAML::Node topics = info["topics_with_message_count"]; topics && topics.IsSequence())
        for (const YAML::Node& t : topics)
          if (t["topic_metadata"] && t["topic_metadata"]["name"] && t["message_count"])
            counts_[t["topic_metadata"]["name"].as<std::string>()] = t["message_count"].as<std::size_t>();
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(meta.string() + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.rfind(path, 0) == 0) throw;  // a file's own error names it
      throw std::runtime_error(meta.string() + ": " + what);
    }
  } else {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(path))
      if (e.path().extension() == ".mcap" || e.path().extension() == ".db3") found.push_back(e.path());
    if (found.empty())
      throw std::runtime_error(path + ": a folder without metadata.yaml or .mcap/.db3 files, expected a rosbag2 "
                                      "recording (or give a ROS 1 .bag file)");
    std::sort(found.begin(), found.end(), [](const fs::path& a, const fs::path& b) {
      const std::size_t na = split_number(a), nb = split_number(b);
      return na != nb ? na < nb : a < b;
    });
    for (const fs::path& p : found) files_.push_back(open_file(p.string(), ""));
  }
  for (const auto& f : files_)
    for (const TopicInfo& t : f->topics()) {
      const auto known = types_.find(t.name);
      if (known != types_.end() && known->second != t.type)
        throw std::runtime_error(f->path() + ": topic " + t.name + " is " + t.type + ", an earlier file has it as " +
                                 known->second);
      types_[t.name] = t.type;
      encodings_[t.name] = t.encoding;
    }
}

Recording::~Recording() = default;

std::optional<std::size_t> Recording::count(const std::string& topic) const {
  if (const auto c = counts_.find(topic); c != counts_.end()) return c->second;
  std::size_t n = 0;
  for (const auto& f : files_) {
    const auto c = f->count(topic);
    if (!c) return std::nullopt;
    n += *c;
  }
  return n;
}

void Recording::start(const std::set<std::string>& topics) {
  wanted_ = topics;
  at_ = 0;
  files_[0]->start(wanted_);
}

bool Recording::next(StoredMessage& message) {
  while (!files_[at_]->next(message)) {
    if (at_ + 1 == files_.size()) return false;
    files_[++at_]->start(wanted_);
  }
  return true;
}

const std::string& Recording::file() const { return files_[at_]->path(); }

}  // namespace esoc::ros2
