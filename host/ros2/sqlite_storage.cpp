#include "ros2/sqlite_storage.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include <sqlite3.h>
#include <sys/stat.h>

namespace esoc::ros2 {
namespace {

// A path as an SQLite URI's path: the characters a URI gives meaning escaped.
std::string uri_path(const std::string& path) {
  std::string s;
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", static_cast<unsigned char>(c));
      s += hex;
    } else {
      s += c;
    }
  }
  return s;
}

class SqliteStorage final : public Storage {
 public:
  explicit SqliteStorage(const std::string& path) : path_(path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw std::runtime_error(path + ": cannot read: not a regular file");
    const std::string uri = "file:" + uri_path(path) + "?immutable=1";
    sqlite3_stmt* q = nullptr;
    try {
      if (sqlite3_open_v2(uri.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX,
                          nullptr) != SQLITE_OK)
        fail("cannot open as SQLite");
      q = prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id");
      while (step(q)) {
        const auto id = sqlite3_column_int64(q, 0);
        TopicInfo t{text(q, 1), text(q, 2), text(q, 3)};
        ids_[t.name] = id;
        names_[id] = t.name;
        topics_.push_back(std::move(t));
      }
      sqlite3_finalize(q);
    } catch (...) {
      sqlite3_finalize(q);
      sqlite3_close(db_);
      throw;
    }
  }
  ~SqliteStorage() override {
    sqlite3_finalize(messages_);
    sqlite3_close(db_);
  }

  const std::string& path() const override { return path_; }
  const std::vector<TopicInfo>& topics() const override { return topics_; }

  void start(const std::set<std::string>& topics) override {
    std::string in;
    for (const std::string& t : topics) {
      const auto id = ids_.find(t);
      if (id == ids_.end()) continue;
      in += (in.empty() ? "" : ",") + std::to_string(id->second);
    }
    sqlite3_finalize(messages_);
    messages_ = prepare("SELECT topic_id, timestamp, data FROM messages WHERE topic_id IN (" + in +
                        ") ORDER BY timestamp, id");
    row_ = 0;
  }

  bool next(StoredMessage& m) override {
    if (!step(messages_)) return false;
    ++row_;
    const auto topic = names_.find(sqlite3_column_int64(messages_, 0));
    if (topic == names_.end()) fail("message row " + std::to_string(row_) + " names no topic of the topics table");
    const auto stamp = sqlite3_column_int64(messages_, 1);
    if (sqlite3_column_type(messages_, 2) != SQLITE_BLOB && sqlite3_column_type(messages_, 2) != SQLITE_NULL)
      fail(topic->second + " message row " + std::to_string(row_) + ": data is not a BLOB");
    m.topic = &topic->second;
    m.log_time = static_cast<std::uint64_t>(stamp);
    m.data = static_cast<const std::uint8_t*>(sqlite3_column_blob(messages_, 2));
    m.size = static_cast<std::size_t>(sqlite3_column_bytes(messages_, 2));
    return true;
  }

  std::optional<std::size_t> count(const std::string& topic) const override {
    const auto id = ids_.find(topic);
    if (id == ids_.end()) return 0;
    const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> q(
        prepare("SELECT COUNT(*) FROM messages WHERE topic_id = " + std::to_string(id->second)), sqlite3_finalize);
    return step(q.get()) ? static_cast<std::size_t>(sqlite3_column_int64(q.get(), 0)) : 0;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what + (db_ ? std::string(": ") + sqlite3_errmsg(db_) : ""));
  }
  sqlite3_stmt* prepare(const std::string& sql) const {
    sqlite3_stmt* q = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &q, nullptr) != SQLITE_OK)
      fail("not a rosbag2 SQLite file (" + sql.substr(0, sql.find(" FROM")) + " ... failed)");
    return q;
  }
  bool step(sqlite3_stmt* q) const {
    const int rc = sqlite3_step(q);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("cannot read");
  }
  static std::string text(sqlite3_stmt* q, int column) {
    const auto* t = sqlite3_column_text(q, column);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* messages_ = nullptr;
  std::vector<TopicInfo> topics_;
  std::map<std::string, sqlite3_int64> ids_;
  std::map<sqlite3_int64, std::string> names_;
  std::size_t row_ = 0;
};

}  // namespace

std::unique_ptr<Storage> open_sqlite(const std::string& path) { return std::make_unique<SqliteStorage>(path); }

}  // namespace esoc::ros2
