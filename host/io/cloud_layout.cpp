#include "io/cloud_layout.hpp"

#include <array>
#include <cmath>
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

// A field's bytes in host order.
template <typename T>
T read_as(const std::uint8_t* p, bool swap) {
  std::array<std::uint8_t, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

// A time field's value in seconds: floating types as they are, integers
// as nanoseconds.
double read_time(const std::uint8_t* p, FieldType type, bool swap) {
  switch (type) {
    case FieldType::Int8: return read_as<std::int8_t>(p, swap) * 1e-9;
    case FieldType::Uint8: return read_as<std::uint8_t>(p, swap) * 1e-9;
    case FieldType::Int16: return read_as<std::int16_t>(p, swap) * 1e-9;
    case FieldType::Uint16: return read_as<std::uint16_t>(p, swap) * 1e-9;
    case FieldType::Int32: return read_as<std::int32_t>(p, swap) * 1e-9;
    case FieldType::Uint32: return read_as<std::uint32_t>(p, swap) * 1e-9;
    case FieldType::Float32: return read_as<float>(p, swap);
    case FieldType::Float64: return read_as<double>(p, swap);
  }
  return 0;
}

std::uint32_t type_bytes(FieldType t) {
  switch (t) {
    case FieldType::Int8: case FieldType::Uint8: return 1;
    case FieldType::Int16: case FieldType::Uint16: return 2;
    case FieldType::Int32: case FieldType::Uint32: case FieldType::Float32: return 4;
    case FieldType::Float64: return 8;
  }
  return 0;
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

bool decode_point_times(const CloudLayout& layout, const std::uint8_t* data, double stamp_s, std::vector<float>& times) {
  times.clear();
  const CloudField* field = nullptr;
  for (const char* name : {"time", "t", "timestamp", "offset_time", "time_offset"}) {
    for (const CloudField& f : layout.fields)
      if (f.name == name) field = &f;
    if (field) break;
  }
  if (!field) return false;
  const auto type = static_cast<FieldType>(field->datatype);
  const std::uint32_t bytes = type_bytes(type);
  if (bytes == 0)
    throw std::invalid_argument("field " + field->name + ": datatype " + std::to_string(field->datatype) +
                                ", expected 1 to 8 (a PointField type)");
  if (std::uint64_t(field->offset) + bytes > layout.point_step)
    throw std::invalid_argument("field " + field->name + ": offset " + std::to_string(field->offset) + " + " +
                                std::to_string(bytes) + " bytes is past point_step " + std::to_string(layout.point_step));
  const bool swap = layout.is_bigendian != host_is_big_endian();
  times.resize(std::size_t(layout.width) * layout.height);
  if (times.empty()) return true;  // no points: not a billion empty rows either
  std::size_t k = 0;
  for (std::uint32_t row = 0; row < layout.height; ++row) {
    const std::uint8_t* p = data + std::size_t(row) * layout.row_step + field->offset;
    for (std::uint32_t i = 0; i < layout.width; ++i, p += layout.point_step) {
      double t = read_time(p, type, swap);
      if (std::fabs(t) > 1e6) t -= stamp_s;  // absolute: since an epoch
      if (!(std::fabs(t) <= kMostPointTimeS))
        throw std::invalid_argument("field " + field->name + ": point " + std::to_string(k) + "'s time is " +
                                    std::to_string(t) + " s from the cloud's stamp, expected within " +
                                    std::to_string(kMostPointTimeS) + " s");
      times[k++] = static_cast<float>(t);
    }
  }
  return true;
}

}  // namespace esoc
