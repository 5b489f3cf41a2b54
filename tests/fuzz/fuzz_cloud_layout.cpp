// PointCloud2 decoding (cloud_layout): the input's first bytes are the
// layout (height, width, point and row steps, byte order, up to eight
// fields with a one-letter name, offset, datatype and count), the rest the
// cloud's data.
#include <cstring>
#include <exception>
#include <vector>

#include "io/cloud_layout.hpp"

namespace {

// Reads `n` bytes as an unsigned number, little-endian; 0 past the end.
std::uint32_t take(const std::uint8_t*& p, const std::uint8_t* end, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i, ++p)
    if (p < end) v |= static_cast<std::uint32_t>(*p) << (8 * i);
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t *p = data, *end = data + size;
  esoc::CloudLayout layout;
  // Small dimensions mostly, so that the decoder's loops get reached.
  layout.height = take(p, end, 2);
  layout.width = take(p, end, 2);
  layout.point_step = take(p, end, 2);
  layout.row_step = take(p, end, 4);
  layout.is_bigendian = take(p, end, 1) & 1;
  const std::uint32_t fields = take(p, end, 1) % 9;
  const char names[] = "xyzirt_X";
  for (std::uint32_t f = 0; f < fields; ++f) {
    esoc::CloudField field;
    field.name = std::string(1, names[take(p, end, 1) % 8]);
    field.offset = take(p, end, 2);
    field.datatype = static_cast<std::uint8_t>(take(p, end, 1));
    field.count = take(p, end, 1);
    layout.fields.push_back(field);
  }
  const std::size_t rest = p < end ? static_cast<std::size_t>(end - p) : 0;
  std::vector<float> xyz;
  try {
    esoc::decode_xyz(layout, p < end ? p : data, rest, xyz);
  } catch (const std::exception&) {
  }
  return 0;
}
