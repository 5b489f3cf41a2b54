/* Hash engine, step 1 (beyond the paper): every raw point decided on its
 * own, scope class, floor cut, world frame and voxel key (esoc_hash_classify),
 * the data-parallel half of the engine. Work-item k decides the
 * ESOC_POINTS_PER_ITEM points from k times that on: one on the FPGA, whose
 * pipeline takes a work-item a cycle; a run on a CPU device, where that loop
 * over points is what the compiler vectorises (PoCL 3.1 packs a lone point's
 * x and y into pairs first, and then leaves its loop over work-items scalar). */
#include "common/esoc_hash.h"
#include "common/esoc_kernel.h"

__kernel void hash_points(__global const float *restrict raw, uint n, float max_range_sq, float4 row0, float4 row1,
                          float4 row2, float scale, int floor_fixed, float inv_leaf,
                          __global esoc_hash_point *restrict points) {
  uint first = get_global_id(0) * ESOC_POINTS_PER_ITEM;
  if (first >= n) return;
  uint end = n - first < ESOC_POINTS_PER_ITEM ? n : first + ESOC_POINTS_PER_ITEM;
  esoc_rigid pose = esoc_rigid_from_rows(row0, row1, row2);
  for (uint i = first; i < end; ++i) {
    esoc_hash_point h = esoc_hash_classify(esoc_load_p3f(raw, i), max_range_sq, pose, scale, floor_fixed, inv_leaf);
    /* field by field: PoCL stores a whole struct through a temporary */
    points[i].key = h.key;
    points[i].x = h.x;
    points[i].y = h.y;
    points[i].z = h.z;
    points[i].status = h.status;
  }
}
