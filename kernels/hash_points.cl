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
  esoc_rigid pose;
  pose.r00 = row0.x, pose.r01 = row0.y, pose.r02 = row0.z, pose.tx = row0.w;
  pose.r10 = row1.x, pose.r11 = row1.y, pose.r12 = row1.z, pose.ty = row1.w;
  pose.r20 = row2.x, pose.r21 = row2.y, pose.r22 = row2.z, pose.tz = row2.w;
  points[i] = esoc_hash_classify(esoc_load_p3f(raw, i), max_range_sq, pose, scale, floor_fixed, inv_leaf);
}
