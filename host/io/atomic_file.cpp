#include "atomic_file.hpp"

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

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, Sync sync) {
  static std::atomic<unsigned> serial{0};
  const fs::path target(path);
  const fs::path tmp = directory_of(target) / ("." + target.filename().string() + kMark + std::to_string(::getpid()) +
                                               "." + std::to_string(serial++));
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
    const long pid = pid_in(name);
    if (name.rfind(prefix, 0) != 0 || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue;  // its writer still runs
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
