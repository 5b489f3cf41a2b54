#include "core/params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace esoc {
namespace {

void require(bool ok, const char* field, const std::string& expected) {
  if (!ok) throw std::invalid_argument(std::string("parameter ") + field + ": expected " + expected);
}

}  // namespace

void Params::validate() const {
  const ScanParams& s = scan;
  const PaperParams& q = paper;
  const RegistrationParams& r = registration;
  require(std::isfinite(s.max_range_m) && s.max_range_m > 0, "range", "a positive number of metres");
  require(std::isfinite(s.scale) && s.scale >= 1, "scale", "at least 1 unit per metre");
  // Fixed-point coordinates, their differences and 64-bit sums must not
  // overflow: |v| <= range * scale stays below 2^30.
  require(s.max_range_m * s.scale <= 1073741823.0, "range*scale", "at most 2^30 - 1 fixed-point units");
  require(std::isfinite(s.floor_z_m) && std::fabs(s.floor_z_m * s.scale) <= 1073741823.0, "floor",
          "a finite height within the fixed-point range");
  // More than this is not a calibration error but a wrong sensor model.
  require(std::isfinite(s.elevation_correction_deg) && std::fabs(s.elevation_correction_deg) <= 10,
          "elevation-correction", "an angle from -10 to 10 degrees");
  require(std::isfinite(s.min_range_m) && s.min_range_m >= 0 && s.min_range_m < s.max_range_m, "min-range",
          "a distance of 0 or more, below --range");
  bool box_ok = true;
  for (int a = 0; a < 3; ++a)
    box_ok = box_ok && std::isfinite(s.self_box[a]) && std::isfinite(s.self_box[a + 3]) && s.self_box[a] < s.self_box[a + 3];
  require(!s.has_self_box || box_ok, "self-box", "x0,y0,z0,x1,y1,z1 with each minimum below its maximum (m)");
  require(std::isfinite(q.neighbour_m) && q.neighbour_m >= 0, "neighbour", "a non-negative number of metres");
  require(q.neighbour_m * s.scale <= 1073741823.0, "neighbour", "a radius within the fixed-point range");
  require(std::isfinite(q.match_m) && q.match_m >= 0, "match", "a non-negative number of metres");
  require(s.raw_capacity >= 1, "raw-capacity", "at least 1 point");
  require(s.input_capacity >= 1, "input-capacity", "at least 1 point");
  require(q.quadrant_capacity >= 1, "quadrant-capacity", "at least 1 point");
  require(q.voxel_capacity >= 1, "voxel-capacity", "at least 1 voxel");
  require(s.map_capacity >= 1, "map-capacity", "at least 1 point");
  // Buffers are indexed with 32-bit integers on the device.
  require(s.raw_capacity <= (1u << 26), "raw-capacity", "at most 2^26 points");
  require(s.input_capacity <= (1u << 26), "input-capacity", "at most 2^26 points");
  // The voxel filter keeps one consumed flag per quadrant point in private
  // (on the FPGA, on-chip) memory.
  require(q.quadrant_capacity <= (1u << 16), "quadrant-capacity", "at most 65536 points");
  require(q.voxel_capacity <= (1u << 24), "voxel-capacity", "at most 2^24 voxels");
  require(s.map_capacity <= (1u << 26), "map-capacity", "at most 2^26 points");
  require(std::isfinite(gate.translation_m) && gate.translation_m >= 0, "gate-translation",
          "a non-negative number of metres");
  require(std::isfinite(gate.rotation_deg) && gate.rotation_deg >= 0, "gate-rotation",
          "a non-negative number of degrees");
  require(std::isfinite(gate.revisit_m) && gate.revisit_m >= 0, "revisit", "a non-negative number of metres");
  // The hash engine's fixed-point world coordinates (within +-100 km) must
  // not overflow: 100 km at 10,000 units per metre is below 2^30.
  require(engine != Engine::Hash || s.scale <= 10000, "scale", "at most 10000 units per metre with the hash engine");
  // Cells within +-100 km at 1 mm stay below 2^31 before the range check.
  require(std::isfinite(hash.leaf_m) && hash.leaf_m >= 0.001 && hash.leaf_m <= 1000, "leaf",
          "a voxel side from 0.001 to 1000 m");
  require(hash.min_points >= 1, "min-points", "at least 1 point per voxel");
  require(r.mode == Registration::Off || engine == Engine::Hash, "registration",
          "off with the paper engine (registration is the hash engine's)");
  // Each point's terms of the normal equations are at most the squared lever
  // arm (the range) in units of 2^-24: 2^15 points of 200 m sum below 2^63.
  // Fewer points than registration needs correspondences would keep every
  // scan at its prior, silently.
  require(r.points >= kMinCorrespondences && r.points <= (1u << 15), "registration-points",
          "from " + std::to_string(kMinCorrespondences) +
              " to 32768 points (registration keeps the prior when fewer find a plane)");
  require(r.mode == Registration::Off || s.max_range_m <= 200, "range", "at most 200 m with registration");
  require(r.iterations >= 1 && r.iterations <= 100, "registration-iterations",
          "from 1 to 100 iterations");
  require(r.degeneracy > 0 && r.degeneracy < 1, "registration-degeneracy",
          "an eigenvalue per unit of weight above 0 and below 1");
  require(r.degeneracy_no_odometry > 0 && r.degeneracy_no_odometry < 1,
          "registration-degeneracy-no-odometry", "an eigenvalue per unit of weight above 0 and below 1");
  require(std::isfinite(r.odometry_jump_m) && r.odometry_jump_m > 0, "odometry-jump", "a positive distance");
  require(std::isfinite(r.max_speed_mps) && r.max_speed_mps >= 0, "max-speed", "a non-negative speed");
  require(std::isfinite(r.odometry_tilt_error_deg) && r.odometry_tilt_error_deg >= 0,
          "odometry-tilt-error", "an angle of 0 or more");
  require(r.mode == Registration::Off || (std::isfinite(r.distance_m) && r.distance_m > 0 &&
                                                  r.distance_m <= 2 * hash.leaf_m),
          "registration-distance", "a positive distance of at most two voxel sides (--leaf)");
}

float ScanParams::max_range_sq() const { return static_cast<float>(max_range_m * max_range_m); }
float ScanParams::scale_f() const { return static_cast<float>(scale); }
float ScanParams::inv_scale() const { return static_cast<float>(1.0 / scale); }
std::int32_t ScanParams::floor_fixed() const { return static_cast<std::int32_t>(std::llround(floor_z_m * scale)); }
std::int32_t PaperParams::neighbour_fixed(const ScanParams& scan) const {
  return static_cast<std::int32_t>(std::llround(neighbour_m * scan.scale));
}
float PaperParams::match_tolerance() const { return static_cast<float>(match_m); }
float HashParams::inv_leaf() const { return static_cast<float>(1.0 / leaf_m); }

namespace {

std::uint32_t next_pow2_at_least(std::uint64_t n) {
  std::uint64_t p = 1;
  while (p < n) p <<= 1;
  return static_cast<std::uint32_t>(p);
}

}  // namespace

std::uint32_t Params::hash_scan_slots() const { return next_pow2_at_least(scan.input_capacity + 1ull); }
std::uint32_t Params::hash_map_slots() const { return next_pow2_at_least(2ull * scan.map_capacity); }

double default_hash_leaf_m(double max_range_m) { return std::max(HashParams{}.leaf_m, max_range_m / 100); }

Params hash_engine_defaults(Params p) {
  p.engine = Engine::Hash;
  p.scan.input_capacity = p.scan.raw_capacity;
  p.scan.map_capacity = ESOC_DEFAULT_HASH_MAP_CAP;
  p.registration.mode = Registration::SixDof;
  p.scan.deskew = Deskew::Auto;
  return p;
}

}  // namespace esoc
