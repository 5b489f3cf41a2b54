#include "io/lzf.hpp"

#include <cerrno>
#include <climits>
#include <stdexcept>
#include <string>

#include <lzf.h>

namespace esoc {

// liblzf is the library PCL's binary_compressed comes from (PCL carries a
// copy of it); its decoder checks every reference against both buffers.
std::vector<std::uint8_t> lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::size_t out_size) {
  if (in_size > UINT_MAX || out_size > UINT_MAX)
    throw std::runtime_error("LZF data of " + std::to_string(in_size) + " -> " + std::to_string(out_size) +
                             " bytes is beyond liblzf's 32-bit sizes");
  std::vector<std::uint8_t> out(out_size);
  if (in_size == 0 && out_size == 0) return out;
  errno = 0;
  const unsigned int n = ::lzf_decompress(in, static_cast<unsigned int>(in_size), out.data(),
                                          static_cast<unsigned int>(out_size));
  if (n == 0)
    throw std::runtime_error(errno == E2BIG ? "corrupt LZF data: it decompresses past the declared size"
                                            : "corrupt LZF data: a reference outside the data");
  if (n != out_size)
    throw std::runtime_error("LZF data decompressed to " + std::to_string(n) + " bytes, header says " +
                             std::to_string(out_size));
  return out;
}

}  // namespace esoc
