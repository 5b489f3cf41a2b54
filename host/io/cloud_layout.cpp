#include "io/cloud_layout.hpp"

#include <array>
#include <cstring>
#include <stdexcept>

namespace esoc {
namespace {

const char* type_name(std::uint8_t t) {
  static const char* const names[] = {"int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  return t >= 1 && t <= 8 ? names[t - 1] : "unknown";
}

bool host_is_big_endian() {
  const std::uint16_t one = 1;
  std::uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

// The byte offset and width (4 or 8) of coordinate `name`.
struct Coordinate {
  std::uint32_t offset;
  std::uint32_t bytes;
};

Coordinate find_coordinate(const CloudLayout& layout, const char* name) {
  for (const CloudField& f : layout.fields) {
    if (f.name != name) continue;
    const auto type = static_cast<FieldType>(f.datatype);
    if (type != FieldType::Float32 && type != FieldType::Float64)
      throw std::invalid_argument(std::string("field ") + name + ": datatype " + std::to_string(f.datatype) + " (" +
                                  type_name(f.datatype) + "), expected float32 (7) or float64 (8)");
    if (f.count < 1)
      throw std::invalid_argument(std::string("field ") + name + ": count 0, expected at least 1");
    const std::uint32_t bytes = type == FieldType::Float32 ? 4 : 8;
    if (std::uint64_t(f.offset) + bytes > layout.point_step)
      throw std::invalid_argument(std::string("field ") + name + ": offset " + std::to_string(f.offset) + " + " +
                                  std::to_string(bytes) + " bytes is past point_step " +
                                  std::to_string(layout.point_step));
    return {f.offset, bytes};
  }
  std::string have;
  for (const CloudField& f : layout.fields) have += (have.empty() ? "" : ", ") + f.name;
  throw std::invalid_argument(std::string("no field ") + name + " (fields: " + (have.empty() ? "none" : have) +
                              "), expected x, y and z");
}

float read_coordinate(const std::uint8_t* p, std::uint32_t bytes, bool swap) {
  std::array<std::uint8_t, 8> b;
  std::memcpy(b.data(), p, bytes);
  if (swap)
    for (std::uint32_t i = 0; i < bytes / 2; ++i) std::swap(b[i], b[bytes - 1 - i]);
  if (bytes == 4) {
    float f;
    std::memcpy(&f, b.data(), 4);
    return f;
  }
  double d;
  std::memcpy(&d, b.data(), 8);
  return static_cast<float>(d);
}

}  // namespace

void decode_xyz(const CloudLayout& layout, const std::uint8_t* data, std::size_t size, std::vector<float>& xyz) {
  const Coordinate c[3] = {find_coordinate(layout, "x"), find_coordinate(layout, "y"), find_coordinate(layout, "z")};
  const std::uint64_t row_bytes = std::uint64_t(layout.width) * layout.point_step;
  if (layout.row_step < row_bytes)
    throw std::invalid_argument("row_step " + std::to_string(layout.row_step) + " is shorter than width " +
                                std::to_string(layout.width) + " x point_step " + std::to_string(layout.point_step));
  const std::uint64_t need = std::uint64_t(layout.row_step) * layout.height;
  if (size < need)
    throw std::invalid_argument("data is " + std::to_string(size) + " bytes, expected row_step " +
                                std::to_string(layout.row_step) + " x height " + std::to_string(layout.height) +
                                " = " + std::to_string(need));
  const bool swap = layout.is_bigendian != host_is_big_endian();
  const bool packed_floats = !swap && c[0].bytes == 4 && c[1].bytes == 4 && c[2].bytes == 4 &&
                             c[1].offset == c[0].offset + 4 && c[2].offset == c[0].offset + 8;
  xyz.resize(std::size_t(3) * layout.width * layout.height);
  if (xyz.empty()) return;  // no points: not a billion empty rows either
  float* out = xyz.data();
  for (std::uint32_t row = 0; row < layout.height; ++row) {
    const std::uint8_t* p = data + std::size_t(row) * layout.row_step;
    for (std::uint32_t i = 0; i < layout.width; ++i, p += layout.point_step, out += 3) {
      if (packed_floats) {
        std::memcpy(out, p + c[0].offset, 12);  // the common layout: one copy
        continue;
      }
      for (int k = 0; k < 3; ++k) out[k] = read_coordinate(p + c[k].offset, c[k].bytes, swap);
    }
  }
}

}  // namespace esoc
