#include "kitti_bin.hpp"

#include <cstring>
#include <stdexcept>

#include "atomic_file.hpp"
#include "text.hpp"

namespace esoc {

std::vector<float> read_kitti_bin(const std::string& path) {
  const std::string bytes = read_file(path);
  constexpr std::size_t record = 4 * sizeof(float);
  if (bytes.size() % record != 0)
    throw std::runtime_error(path + ": " + std::to_string(bytes.size()) +
                             " bytes is not a whole number of 16-byte points (x, y, z, intensity as float32): "
                             "truncated file?");
  const std::size_t n = bytes.size() / record;
  std::vector<float> xyz(3 * n);
  for (std::size_t i = 0; i < n; ++i) std::memcpy(&xyz[3 * i], bytes.data() + i * record, 3 * sizeof(float));
  return xyz;
}

void write_kitti_bin(const std::string& path, const std::vector<float>& xyz, float intensity) {
  write_atomically(path, [&](std::ostream& out) {
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
      const float rec[4] = {xyz[i], xyz[i + 1], xyz[i + 2], intensity};
      out.write(reinterpret_cast<const char*>(rec), sizeof(rec));
    }
  });
}

}  // namespace esoc
