// The paper engine's stages (semantics steps 2-7) on buffers allocated once
// at capacity: the OpenCL kernels (kernels/paper/), the CPU reference and
// the HLS components implement them.
#pragma once

#include <cstdint>
#include <vector>

#include "core/backend.hpp"
#include "common/esoc_point.h"

namespace esoc {

// The buffers of the paper engine, in the layout the kernels use: packed
// xyz, quadrant q at offset q * capacity.
struct StageBuffers {
  std::vector<float> kept;                // input_capacity x 3
  std::vector<std::int32_t> quadrants;    // 4 x quadrant_capacity x 3
  std::vector<std::int32_t> voxels;       // 4 x voxel_capacity x 3
  std::vector<float> map;                 // map_capacity x 3
  Counters counters{};
};

StageBuffers allocate_buffers(const Params& params);

// Throws std::length_error when a map (packed xyz) does not fit the map buffer.
void require_map_fits(const Params& params, const std::vector<float>& xyz);

class PaperBackend : public Backend {
 public:
  // The stages, called in data order. The OpenCL backend only enqueues and
  // overlaps what the data allows; results are visible after finish().
  virtual void scope_limit(const float* xyz, std::uint32_t n) = 0;
  virtual void quadrant_scatter() = 0;
  virtual void voxel_filter() = 0;  // the four quadrants, independently
  virtual void map_init() = 0;
  virtual void map_transform(const esoc_motion& motion) = 0;
  virtual void map_transform_rigid(const esoc_rigid& motion) = 0;  // 6-DoF mode
  virtual void map_update() = 0;

  // Replaces the map (packed xyz); for tests and for resuming a map.
  virtual void load_map(const std::vector<float>& xyz) = 0;
  // The map's points (packed xyz, LiDAR frame), read back on request.
  virtual std::vector<float> read_map() = 0;
  // Every buffer, for the tests that compare backends stage by stage.
  virtual StageBuffers read_buffers() = 0;
};

}  // namespace esoc
