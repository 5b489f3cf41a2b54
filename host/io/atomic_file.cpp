#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace esoc {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMark = ".esoc-tmp.";

void fsync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + p.string() + " to flush it: " + std::strerror(errno));
  const int r = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (r != 0) throw std::runtime_error("flushing " + p.string() + " failed: " + std::strerror(e));
}

fs::path directory_of(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// The PID in ".NAME.esoc-tmp.PID.N", or 0.
long pid_in(const std::string& name) {
  const auto at = name.rfind(kMark);
  if (name.empty() || name[0] != '.' || at == std::string::npos) return 0;
  char* end = nullptr;
  const long pid = std::strtol(name.c_str() + at + std::strlen(kMark), &end, 10);
  return end && *end == '.' ? pid : 0;
}

}  // namespace

bool is_temporary_name(const std::string& name) { return pid_in(name) > 0; }

bool temporary_is_stale(const std::string& name) {
  const long pid = pid_in(name);
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM;
}

std::string temporary_for(const std::string& path) {
  static std::atomic<unsigned> serial{0};
  const fs::path target(path);
  return (directory_of(target) / ("." + target.filename().string() + kMark + std::to_string(::getpid()) + "." +
                                  std::to_string(serial++)))
      .string();
}

std::string folder_of(const std::string& path) { return directory_of(fs::path(path)).string(); }

void flush_file(const std::string& path) { fsync_path(path, O_RDONLY); }

void flush_folder(const std::string& dir) { fsync_path(dir, O_RDONLY | O_DIRECTORY); }

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, Sync sync) {
  const fs::path target(path);
  const fs::path tmp = temporary_for(path);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot create " + tmp.string());
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("writing " + tmp.string() + " failed (disk full?)");
    }
    if (sync == Sync::Durable) fsync_path(tmp, O_RDONLY);
    fs::rename(tmp, target);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(path + ": " + e.what());
  }
  if (sync == Sync::Durable) {
    try {
      fsync_path(directory_of(target), O_RDONLY | O_DIRECTORY);  // the rename itself
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
  }
}

namespace {

std::size_t sweep(const fs::path& dir, const std::string& prefix) {
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !temporary_is_stale(name)) continue;  // not one, or its writer still runs
    std::error_code ignored;
    removed += fs::remove(entry.path(), ignored);
  }
  return removed;
}

}  // namespace

std::size_t sweep_stale_temporaries(const std::string& path) {
  const fs::path target(path);
  return sweep(directory_of(target), "." + target.filename().string() + kMark);
}

std::size_t sweep_stale_temporaries_in(const std::string& dir) { return sweep(dir, "."); }

}  // namespace esoc
