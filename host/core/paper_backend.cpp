#include "core/paper_backend.hpp"

#include <stdexcept>

namespace esoc {

StageBuffers allocate_buffers(const Params& params) {
  StageBuffers b;
  b.kept.assign(std::size_t{params.scan.input_capacity} * 3, 0.0f);
  b.quadrants.assign(std::size_t{params.paper.quadrant_capacity} * 12, 0);
  b.voxels.assign(std::size_t{params.paper.voxel_capacity} * 12, 0);
  b.map.assign(std::size_t{params.scan.map_capacity} * 3, 0.0f);
  return b;
}

void require_map_fits(const Params& params, const std::vector<float>& xyz) {
  if (xyz.size() % 3 != 0) throw std::length_error("a map must hold whole points (3 floats each)");
  if (xyz.size() / 3 > params.scan.map_capacity)
    throw std::length_error("map of " + std::to_string(xyz.size() / 3) + " points exceeds the map capacity of " +
                            std::to_string(params.scan.map_capacity));
}

}  // namespace esoc
