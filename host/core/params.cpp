#include "params.hpp"

#include <cmath>
#include <stdexcept>

namespace esoc {
namespace {

void require(bool ok, const char* field, const std::string& expected) {
  if (!ok) throw std::invalid_argument(std::string("parameter ") + field + ": expected " + expected);
}

}  // namespace

void Params::validate() const {
  require(std::isfinite(max_range_m) && max_range_m > 0, "range", "a positive number of metres");
  require(std::isfinite(scale) && scale >= 1, "scale", "at least 1 unit per metre");
  // Fixed-point coordinates, their differences and 64-bit sums must not
  // overflow: |v| <= range * scale stays below 2^30.
  require(max_range_m * scale <= 1073741823.0, "range*scale", "at most 2^30 - 1 fixed-point units");
  require(std::isfinite(floor_z_m) && std::fabs(floor_z_m * scale) <= 1073741823.0, "floor",
          "a finite height within the fixed-point range");
  require(std::isfinite(neighbour_m) && neighbour_m >= 0, "neighbour", "a non-negative number of metres");
  require(neighbour_m * scale <= 1073741823.0, "neighbour", "a radius within the fixed-point range");
  require(std::isfinite(match_m) && match_m >= 0, "match", "a non-negative number of metres");
  require(raw_capacity >= 1, "raw-capacity", "at least 1 point");
  require(input_capacity >= 1, "input-capacity", "at least 1 point");
  require(quadrant_capacity >= 1, "quadrant-capacity", "at least 1 point");
  require(voxel_capacity >= 1, "voxel-capacity", "at least 1 voxel");
  require(map_capacity >= 1, "map-capacity", "at least 1 point");
  // Buffers are indexed with 32-bit integers on the device.
  require(raw_capacity <= (1u << 26), "raw-capacity", "at most 2^26 points");
  require(input_capacity <= (1u << 26), "input-capacity", "at most 2^26 points");
  // The voxel filter keeps one consumed flag per quadrant point in private
  // (on the FPGA, on-chip) memory.
  require(quadrant_capacity <= (1u << 16), "quadrant-capacity", "at most 65536 points");
  require(voxel_capacity <= (1u << 24), "voxel-capacity", "at most 2^24 voxels");
  require(map_capacity <= (1u << 26), "map-capacity", "at most 2^26 points");
  require(std::isfinite(gate_translation_m) && gate_translation_m >= 0, "gate-translation",
          "a non-negative number of metres");
  require(std::isfinite(gate_rotation_deg) && gate_rotation_deg >= 0, "gate-rotation",
          "a non-negative number of degrees");
  require(std::isfinite(revisit_m) && revisit_m >= 0, "revisit", "a non-negative number of metres");
}

float Params::max_range_sq() const { return static_cast<float>(max_range_m * max_range_m); }
float Params::scale_f() const { return static_cast<float>(scale); }
float Params::inv_scale() const { return static_cast<float>(1.0 / scale); }
std::int32_t Params::floor_fixed() const { return static_cast<std::int32_t>(std::llround(floor_z_m * scale)); }
std::int32_t Params::neighbour_fixed() const {
  return static_cast<std::int32_t>(std::llround(neighbour_m * scale));
}
float Params::match_tolerance() const { return static_cast<float>(match_m); }

}  // namespace esoc
