#include "lzf.hpp"

#include <stdexcept>
#include <string>

namespace esoc {

// The liblzf format: a control byte below 32 starts a run of ctrl + 1
// literals; otherwise its top 3 bits are the match length - 2 (7: one more
// length byte follows) and the low 5 bits with the next byte the distance - 1.
std::vector<std::uint8_t> lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::size_t out_size) {
  std::vector<std::uint8_t> out(out_size);
  std::size_t ip = 0, op = 0;
  auto corrupt = [&](const char* why) {
    return std::runtime_error(std::string("corrupt LZF data at byte ") + std::to_string(ip) + ": " + why);
  };
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (ip + len > in_size) throw corrupt("literal run past the end of the input");
      if (op + len > out_size) throw corrupt("literal run past the declared size");
      for (std::size_t k = 0; k < len; ++k) out[op++] = in[ip++];
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) throw corrupt("match length past the end of the input");
      len += in[ip++];
    }
    if (ip >= in_size) throw corrupt("match distance past the end of the input");
    const std::size_t distance = ((ctrl & 0x1fu) << 8) + in[ip++] + 1;
    len += 2;
    if (distance > op) throw corrupt("match before the start of the output");
    if (op + len > out_size) throw corrupt("match past the declared size");
    for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - distance];  // may overlap
  }
  if (op != out_size)
    throw std::runtime_error("LZF data decompressed to " + std::to_string(op) + " bytes, header says " +
                             std::to_string(out_size));
  return out;
}

}  // namespace esoc
