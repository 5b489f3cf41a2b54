#include "io/kitti_bin.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace esoc {

std::vector<float> read_kitti_bin(const std::string& path) {
  std::vector<float> xyz;
  read_kitti_bin(path, xyz);
  return xyz;
}

void read_kitti_bin(const std::string& path, std::vector<float>& xyz, std::size_t max_points) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, &std::fclose);
  struct stat st {};
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) throw std::runtime_error(path + ": not a regular file");
  constexpr std::size_t record = 4 * sizeof(float);
  const auto bytes = static_cast<std::size_t>(st.st_size);
  if (bytes % record != 0)
    throw std::runtime_error(path + ": " + std::to_string(bytes) +
                             " bytes is not a whole number of 16-byte points (x, y, z, intensity as float32): "
                             "truncated file?");
  const std::size_t n = bytes / record;
  if (n > max_points)
    throw std::runtime_error(path + ": " + std::to_string(n) + " points exceed the raw capacity of " +
                             std::to_string(max_points) + " (--raw-capacity); not read");
  xyz.resize(3 * n);
  // Records a block at a time through a small buffer, x y z kept.
  float block[4 * 1024];
  for (std::size_t done = 0; done < n;) {
    const std::size_t m = std::min<std::size_t>(n - done, 1024);
    if (std::fread(block, record, m, f) != m) throw std::runtime_error(path + ": read error or the file shrank");
    for (std::size_t i = 0; i < m; ++i) std::memcpy(&xyz[3 * (done + i)], &block[4 * i], 3 * sizeof(float));
    done += m;
  }
  if (std::fgetc(f) != EOF) throw std::runtime_error(path + ": the file grew while it was read");
}

void write_kitti_bin(const std::string& path, const std::vector<float>& xyz, float intensity) {
  // Not flushed to the disk one by one: the simulator writes its scans into
  // a temporary folder renamed whole, and can write them again.
  write_atomically(
      path,
      [&](std::ostream& out) {
        for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
          const float rec[4] = {xyz[i], xyz[i + 1], xyz[i + 2], intensity};
          out.write(reinterpret_cast<const char*>(rec), sizeof(rec));
        }
      },
      Sync::Fast);
}

}  // namespace esoc
