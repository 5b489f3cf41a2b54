#include "opencl/program_file.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace esoc {
namespace {

constexpr char kMagic[8] = {'E', 'S', 'O', 'C', 'B', 'I', 'N', '1'};
constexpr std::size_t kHeader = sizeof(kMagic) + 2 * sizeof(std::uint64_t);

}  // namespace

std::uint64_t fnv1a(const unsigned char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

void write_program_file(const std::string& path, const std::vector<unsigned char>& binary) {
  const std::uint64_t size = binary.size(), hash = fnv1a(binary.data(), binary.size());
  write_atomically(path, [&](std::ostream& out) {
    out.write(kMagic, sizeof(kMagic));
    out.write(reinterpret_cast<const char*>(&size), sizeof(size));
    out.write(reinterpret_cast<const char*>(&hash), sizeof(hash));
    out.write(reinterpret_cast<const char*>(binary.data()), static_cast<std::streamsize>(binary.size()));
  });
}

std::vector<unsigned char> read_program_file(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) throw std::runtime_error(path + ": empty program binary");
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    return {bytes.begin(), bytes.end()};  // a vendor binary, checked by its runtime
  std::uint64_t size = 0, hash = 0;
  if (bytes.size() >= kHeader) {
    std::memcpy(&size, bytes.data() + sizeof(kMagic), sizeof(size));
    std::memcpy(&hash, bytes.data() + sizeof(kMagic) + sizeof(size), sizeof(hash));
  }
  if (bytes.size() < kHeader || bytes.size() - kHeader != size)
    throw std::runtime_error(path + ": truncated program binary (expected " + std::to_string(size) + " bytes after the " +
                             std::to_string(kHeader) + "-byte header, found " +
                             std::to_string(bytes.size() < kHeader ? 0 : bytes.size() - kHeader) + ")");
  const auto* payload = reinterpret_cast<const unsigned char*>(bytes.data()) + kHeader;
  if (fnv1a(payload, size) != hash) throw std::runtime_error(path + ": corrupt program binary (checksum mismatch)");
  return {payload, payload + size};
}

}  // namespace esoc
