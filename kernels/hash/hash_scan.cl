/* Hash engine, step 2 (beyond the paper): the decided points, in scan order,
 * through the scope limiter's decimation (every k-th in scope when more than
 * the input capacity are) and into the scan's voxels: per voxel key the
 * 64-bit sums of the fixed-point world coordinates and the count, voxels
 * numbered in first-seen order, in the scan table's slots marked with this
 * scan's number `scan`. Sequential, linear in the points. */
#include "common/esoc_hash.h"
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void hash_scan(__global const esoc_hash_point *restrict points, uint n, uint max_mask, uint scan,
                                  __global esoc_scan_slot *restrict table, __global esoc_voxel_sum *restrict sums,
                                  __global uint *restrict counters) {
  uint stride = 1;
  if (n > ESOC_INPUT_CAP) {
    uint in_scope = 0;
    for (uint i = 0; i < n; ++i) in_scope += esoc_in_scope_status(points[i].status);
    stride = esoc_decimation_stride(in_scope, ESOC_INPUT_CAP);
  }
  uint mask = esoc_scan_mask(n, ESOC_INPUT_CAP, max_mask);
  uint nonfinite = 0, out_of_range = 0, in_scope = 0, kept = 0;
  uint voxels = 0, floor_cut = 0, off_grid = 0;
  for (uint i = 0; i < n; ++i) {
    esoc_hash_point h = points[i];
    nonfinite += h.status == ESOC_POINT_NONFINITE;
    out_of_range += h.status == ESOC_POINT_OUT_OF_RANGE;
    if (!esoc_in_scope_status(h.status) || in_scope++ % stride != 0) continue;
    ++kept;
    floor_cut += h.status == ESOC_POINT_FLOOR;
    off_grid += h.status == ESOC_POINT_OFF_GRID;
    if (h.status != ESOC_POINT_VOXEL) continue;
    uint slot = esoc_scan_find(table, h.key, mask, scan);
    uint voxel = table[slot].voxel;
    if (table[slot].scan != scan) {
      voxel = voxels++;
      table[slot].key = h.key;
      table[slot].voxel = voxel;
      table[slot].scan = scan;
      sums[voxel].sx = 0;
      sums[voxel].sy = 0;
      sums[voxel].sz = 0;
      sums[voxel].count = 0;
      sums[voxel].slot = slot;
    }
    sums[voxel].sx += h.x;
    sums[voxel].sy += h.y;
    sums[voxel].sz += h.z;
    sums[voxel].count += 1;
  }
  ESOC_STORE_SCOPE_COUNTERS(counters, n, nonfinite, out_of_range, in_scope, kept);
  counters[ESOC_C_FLOOR] = floor_cut;
  counters[ESOC_C_KEY_RANGE] = off_grid;
  counters[ESOC_C_SCAN_VOXELS] = voxels;
}
