// The CPU reference of each stage: the oracle the kernels are tested against.
// Written as plain loops over the same buffers and the same per-point
// functions (kernels/common/esoc_point.h) as the kernels.
#pragma once

#include <cstdint>
#include <vector>

#include "backend.hpp"

namespace esoc::reference {

void scope_limit(const Params& p, const float* raw, std::uint32_t n, StageBuffers& b);
void quadrant_scatter(const Params& p, StageBuffers& b);
// `inner_trips`, when given, receives the iterations of the inner loop (the
// data-dependent trip count the FPGA cycle model needs).
void voxel_filter(const Params& p, int quadrant, StageBuffers& b, std::uint64_t* inner_trips = nullptr);
void map_init(const Params& p, StageBuffers& b);
void map_transform(const esoc_motion& m, StageBuffers& b);
void map_transform_rigid(const esoc_rigid& m, StageBuffers& b);
// `search_trips`, when given, receives the map points compared in all.
void map_update(const Params& p, StageBuffers& b, std::uint64_t* search_trips = nullptr);

// The hash engine (kernels/hash_points.cl, hash_scan.cl, hash_merge.cl).
// classify_points decides each raw point (esoc_hash_classify) into `out`.
// hash_scan's work arrays, raw_capacity long with the hash engine, else empty
// (the kernels keep theirs on the device): the scan's decided points, and the
// indices of its kept voxel points.
struct HashScratch {
  explicit HashScratch(const Params& p)
      : points(p.engine == Engine::Hash ? p.raw_capacity : 0), voxel_points(points.size()) {}
  std::vector<esoc_hash_point> points;
  std::vector<std::uint32_t> voxel_points;
};
void classify_points(const float* raw, std::uint32_t n, float max_range_sq, const esoc_rigid& world_from_lidar,
                     float scale, std::int32_t floor_fixed, float inv_leaf, esoc_hash_point* out);
void hash_scan(const Params& p, const float* raw, std::uint32_t n, const esoc_rigid& world_from_lidar, StageBuffers& b,
               HashTables& t, HashScratch& w);
void hash_merge(const Params& p, StageBuffers& b, HashTables& t);

}  // namespace esoc::reference
