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
  esoc_p3f p = esoc_load_p3f(raw, i);
  /* A point the lidar frame drops (scope, floor) needs no world frame: on a
   * CPU device, whose work-items run scalar, skipping it is the cheaper path.
   * The record is the one esoc_hash_classify makes for it. */
  esoc_u32 decided = esoc_hash_local_status(p, max_range_sq, scale, floor_fixed);
  esoc_hash_point h = esoc_hash_dropped(decided);
  if (decided == ESOC_POINT_VOXEL)
    h = esoc_hash_classify(p, max_range_sq, esoc_rigid_from_rows(row0, row1, row2), scale, floor_fixed, inv_leaf);
  /* field by field: PoCL stores a whole struct through a temporary */
  points[i].key = h.key;
  points[i].x = h.x;
  points[i].y = h.y;
  points[i].z = h.z;
  points[i].status = h.status;
}
