/* Hash engine, step 1 (beyond the paper): the raw scan, scope-limited as the
 * paper's limiter does and floor-cut in the LiDAR frame, goes to the world
 * frame and into the scan's voxels: per voxel key the 64-bit sums of the
 * fixed-point coordinates and the count, voxels numbered in first-seen order.
 * One pass, linear in the points; the limiter is fused in so that the scan
 * is read once. */
#include "common/esoc_hash.h"
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void hash_scan(__global const float *restrict raw, uint n, float max_range_sq, float4 row0,
                                  float4 row1, float4 row2, float scale, int floor_fixed, float inv_leaf,
                                  uint max_mask, __global esoc_scan_slot *restrict table,
                                  __global esoc_voxel_sum *restrict sums, __global uint *restrict counters) {
  esoc_rigid pose;
  pose.r00 = row0.x, pose.r01 = row0.y, pose.r02 = row0.z, pose.tx = row0.w;
  pose.r10 = row1.x, pose.r11 = row1.y, pose.r12 = row1.z, pose.ty = row1.w;
  pose.r20 = row2.x, pose.r21 = row2.y, pose.r22 = row2.z, pose.tz = row2.w;
  uint stride = esoc_scope_stride(raw, n, max_range_sq);
  uint mask = esoc_scan_mask(n < ESOC_INPUT_CAP ? n : ESOC_INPUT_CAP, max_mask);
  uint nonfinite = 0, out_of_range = 0, in_scope = 0, kept = 0;
  uint voxels = 0, floor_cut = 0, off_grid = 0;
  for (uint i = 0; i < n; ++i) {
    esoc_p3f p = esoc_load_p3f(raw, i);
    int c = esoc_scope_class(p.x, p.y, p.z, max_range_sq);
    nonfinite += c == ESOC_SCOPE_NONFINITE;
    out_of_range += c == ESOC_SCOPE_OUT_OF_RANGE;
    if (c != ESOC_SCOPE_KEEP || in_scope++ % stride != 0) continue;
    ++kept;
    if (esoc_to_fixed_axis(p.z, scale) < floor_fixed) {
      ++floor_cut;
      continue;
    }
    esoc_p3f w = esoc_transform_rigid(p, pose);
    ulong key = esoc_in_world(w) ? esoc_voxel_key(w, inv_leaf) : ESOC_EMPTY_KEY;
    if (key == ESOC_EMPTY_KEY) { /* the world check comes before any conversion */
      ++off_grid;
      continue;
    }
    esoc_p3i v = esoc_to_fixed(w, scale);
    uint slot = esoc_first_slot(key, mask);
    while (table[slot].key != ESOC_EMPTY_KEY && table[slot].key != key) slot = esoc_next_slot(slot, mask);
    uint voxel = table[slot].voxel;
    if (table[slot].key == ESOC_EMPTY_KEY) {
      voxel = voxels++;
      table[slot].key = key;
      table[slot].voxel = voxel;
      sums[voxel].sx = 0;
      sums[voxel].sy = 0;
      sums[voxel].sz = 0;
      sums[voxel].count = 0;
      sums[voxel].slot = slot;
    }
    sums[voxel].sx += v.x;
    sums[voxel].sy += v.y;
    sums[voxel].sz += v.z;
    sums[voxel].count += 1;
  }
  counters[ESOC_C_POINTS_IN] = n;
  counters[ESOC_C_NONFINITE] = nonfinite;
  counters[ESOC_C_OUT_OF_RANGE] = out_of_range;
  counters[ESOC_C_INPUT_CAP] = in_scope - kept;
  counters[ESOC_C_KEPT] = kept;
  counters[ESOC_C_FLOOR] = floor_cut;
  counters[ESOC_C_KEY_RANGE] = off_grid;
  counters[ESOC_C_SCAN_VOXELS] = voxels;
}
