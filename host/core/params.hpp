// Every constant of the paper's pipeline, with its default (DESIGN.md).
#pragma once

#include <cstdint>
#include <string>

namespace esoc {

struct Params {
  double max_range_m = 2.0;          // scope limiter R (4.2.1)
  double scale = 1000.0;             // fixed-point units per metre (4.3.2: mm)
  double floor_z_m = -0.38;          // floor cut in the LiDAR frame (4.3.2)
  double neighbour_m = 0.100;        // voxel neighbourhood per axis (4.3.3)
  double match_m = 0.035;            // map match tolerance per axis (4.3.4)
  std::uint32_t raw_capacity = 262144;     // points of one raw scan (device buffer)
  std::uint32_t input_capacity = 16384;    // after the scope limiter (4.3)
  std::uint32_t quadrant_capacity = 2048;  // per quadrant
  std::uint32_t voxel_capacity = 256;      // voxels per quadrant
  std::uint32_t map_capacity = 16384;      // map points
  double gate_translation_m = 0.10;  // gate per axis (4.2.2)
  double gate_rotation_deg = 1.0;    // gate on yaw (4.2.2)
  double revisit_m = 0.10;           // revisit radius per axis (DESIGN.md step 1)
  bool six_dof = false;              // map transform: planar (paper) or full 6-DoF

  // Throws std::invalid_argument naming the offending field.
  void validate() const;

  // The single-precision and fixed-point forms every backend receives.
  float max_range_sq() const;
  float scale_f() const;
  float inv_scale() const;
  std::int32_t floor_fixed() const;
  std::int32_t neighbour_fixed() const;
  float match_tolerance() const;
};

}  // namespace esoc
