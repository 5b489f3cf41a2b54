/* Hash engine, step 1 (beyond the paper): every raw point decided on its
 * own, scope class, floor cut, world frame and voxel key (esoc_hash_classify),
 * one work-item per point: the data-parallel half of the engine. */
#include "common/esoc_hash.h"
#include "common/esoc_kernel.h"

__kernel void hash_points(__global const float *restrict raw, uint n, float max_range_sq, float4 row0, float4 row1,
                          float4 row2, float scale, int floor_fixed, float inv_leaf,
                          __global esoc_hash_point *restrict points) {
  uint i = get_global_id(0);
  if (i >= n) return;
  points[i] = esoc_hash_classify(esoc_load_p3f(raw, i), max_range_sq, esoc_rigid_from_rows(row0, row1, row2), scale,
                                 floor_fixed, inv_leaf);
}
