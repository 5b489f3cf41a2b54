// The x, y, z of a point cloud laid out as ROS's sensor_msgs/PointCloud2
// describes it: named fields at byte offsets within a point of `point_step`
// bytes, rows of `row_step` bytes, either byte order. No ROS types here, so
// the decoding is tested (and later fuzzed) without ROS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace esoc {

// sensor_msgs/PointField datatypes.
enum class FieldType : std::uint8_t { Int8 = 1, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

struct CloudField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
};

struct CloudLayout {
  std::uint32_t height = 1, width = 0;  // height 1: unorganised
  std::uint32_t point_step = 0, row_step = 0;
  bool is_bigendian = false;
  std::vector<CloudField> fields;
};

// Packed x, y, z (float32) of every point into `xyz`, reusing its memory.
// Coordinates may be float32 or float64; points with NaNs (is_dense false)
// are kept, for the pipeline to count as non-finite. Throws
// std::invalid_argument naming the field or size at fault and what was
// expected: a missing x, y or z, a coordinate that is not float32/float64,
// a field past the point's end, rows shorter than width x point_step, or
// data shorter than row_step x height.
void decode_xyz(const CloudLayout& layout, const std::uint8_t* data, std::size_t size, std::vector<float>& xyz);

// Each point's time from `stamp_s` (seconds) into `times`, from the first
// field of the drivers' names found: time (Velodyne, Hesai), t (Ouster),
// timestamp (Hesai, RoboSense), offset_time (Livox), time_offset. Floating
// fields are seconds, integer ones nanoseconds; values more than 1e6 s
// are absolute and taken relative to the stamp. False, `times` empty, when
// the cloud has none of them. Call after decode_xyz (it checks the sizes).
// Throws std::invalid_argument naming the field when it is past the
// point's end, or a time is more than kMostPointTimeS from the stamp.
bool decode_point_times(const CloudLayout& layout, const std::uint8_t* data, double stamp_s, std::vector<float>& times);

// A sweep's points lie within this of their cloud's stamp.
constexpr double kMostPointTimeS = 1.0;

}  // namespace esoc
