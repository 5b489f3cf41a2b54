// LZF decompression for PCD's binary_compressed, through liblzf.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace esoc {

// Decompresses `in` into exactly `out_size` bytes; throws std::runtime_error
// on a corrupt stream or a size mismatch.
std::vector<std::uint8_t> lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::size_t out_size);

}  // namespace esoc
