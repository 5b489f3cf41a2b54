// The CPU reference of each stage: the oracle the kernels are tested against.
// Written as plain loops over the same buffers and the same per-point
// functions (kernels/common/esoc_point.h) as the kernels.
#pragma once

#include <cstdint>

#include "core/hash_backend.hpp"
#include "core/paper_backend.hpp"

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
// The reference decides a scan's points a chunk at a time, each point by
// esoc_hash_classify, into the fields' own arrays (small enough for the L1
// cache, and contiguous for vector stores), then takes the chunk's voxel
// points into the scan's voxels before deciding the next chunk.
struct DecidedChunk {
  static constexpr std::uint32_t kPoints = 256;
  esoc_u64 key[kPoints];
  esoc_i32 x[kPoints], y[kPoints], z[kPoints];
  esoc_u32 status[kPoints];
};
// Decides raw points [0, m), m <= DecidedChunk::kPoints.
void classify_chunk(const float* raw, std::uint32_t m, float max_range_sq, const esoc_rigid& world_from_lidar,
                    float scale, std::int32_t floor_fixed, float inv_leaf, DecidedChunk& out);
// The hash engine's stages for scan t.scan_number (advance_scan_number first).
void hash_scan(const Params& p, const float* raw, std::uint32_t n, const esoc_rigid& world_from_lidar, Counters& c,
               HashTables& t);
void hash_merge(const Params& p, Counters& c, HashTables& t);
void hash_refit(const Counters& c, HashTables& t);

// Registration's system at `pose` for the points `xyz` (register.cl).
RegistrationSystem registration_system(const Params& p, const std::vector<float>& xyz, const esoc_rigid& pose,
                                       const HashTables& t, float max_dist_sq, float kernel_sq);

}  // namespace esoc::reference
