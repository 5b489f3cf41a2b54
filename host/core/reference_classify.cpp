// The hash engine's first step on the CPU (kernels/hash_points.cl): every raw
// point decided on its own. Kept in its own file so that it alone is compiled
// for SIMD (host/CMakeLists.txt): esoc_hash_classify has no branches, so the
// loop vectorises, four or eight points at a time, with the same IEEE single
// operations in each lane as the scalar code (bit for bit the same result).
#include "core/reference_stages.hpp"

#include "common/esoc_hash.h"

namespace esoc::reference {

// Baseline x86-64 (SSE2) lacks the 64-bit compares and blends the vector loop
// needs; an AVX2 clone is chosen at load time where the CPU has it.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void classify_chunk(const float* raw, std::uint32_t m, float max_range_sq, const esoc_rigid& world_from_lidar,
                    float scale, std::int32_t floor_fixed, float inv_leaf, DecidedChunk& out) {
  const esoc_rigid pose = world_from_lidar;  // a local copy: `out` cannot alias it
  // De-interleaved first: the vector loop then reads x, y and z with
  // whole-vector loads instead of gathering every coordinate.
  float x[DecidedChunk::kPoints], y[DecidedChunk::kPoints], z[DecidedChunk::kPoints];
  for (std::uint32_t i = 0; i < m; ++i) {
    x[i] = raw[3 * i];
    y[i] = raw[3 * i + 1];
    z[i] = raw[3 * i + 2];
  }
  for (std::uint32_t i = 0; i < m; ++i) {
    const esoc_hash_point h = esoc_hash_classify({x[i], y[i], z[i]}, max_range_sq, pose, scale, floor_fixed, inv_leaf);
    out.key[i] = h.key;
    out.x[i] = h.x;
    out.y[i] = h.y;
    out.z[i] = h.z;
    out.status[i] = h.status;
  }
}

}  // namespace esoc::reference
