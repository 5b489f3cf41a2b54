/* Hash engine, step 3: each voxel of the scan, in first-seen order, is added
 * to the world-frame map table as its centroid, unless the map holds its key
 * already: then the first view stays (under dead reckoning the earliest view
 * of a place carries the least drift). A new voxel of fewer than `min_points`
 * points next to a voxel of at least that many is taken for range outliers of
 * that surface and dropped (counted as sparse); an isolated sparse one, a far
 * surface seen thinly, is kept (docs/hash-engine.md, step 7). The slots of
 * the appended voxels go to `appended`; then every map voxel in their 27
 * cells, whose plane they changed, is listed once to `refits` (after the
 * appends, in one order on every device), for hash_refit to fit. Cost
 * linear in the scan's voxels, whatever the map's size. */
#include "common/esoc_register.h"
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void hash_merge(__global const esoc_scan_slot *restrict table, __global const esoc_voxel_sum *restrict sums,
                                   uint max_mask, uint scan, float inv_scale, uint min_points, uint map_mask,
                                   uint map_capacity, __global esoc_map_slot *restrict map,
                                   __global uint *restrict appended_slots, __global uint *restrict refits,
                                   __global uint *restrict counters) {
  uint voxels = counters[ESOC_C_SCAN_VOXELS];
  uint scan_mask = esoc_scan_mask(counters[ESOC_C_POINTS_IN], ESOC_INPUT_CAP, max_mask);
  uint size = counters[ESOC_C_MAP_SIZE];
  uint matched = 0, appended = 0, dropped = 0, sparse = 0;
  for (uint v = 0; v < voxels; ++v) {
    __global const esoc_voxel_sum *s = sums + v;
    ulong key = table[s->slot].key;
    uint at = esoc_map_find(map, key, map_mask);
    if (map[at].key == key) {
      ++matched;
      continue;
    }
    if (s->count < min_points && esoc_dense_neighbour(table, sums, key, scan_mask, scan, min_points)) {
      sparse += s->count;
      continue;
    }
    if (size == map_capacity) {
      ++dropped;
      continue;
    }
    esoc_p3f m = esoc_to_metres(esoc_centroid(s->sx, s->sy, s->sz, s->count), inv_scale);
    map[at].key = key;
    ++size;
    appended_slots[appended++] = at;
    map[at].x = m.x;
    map[at].y = m.y;
    map[at].z = m.z;
    map[at].nx = map[at].ny = map[at].nz = 0;
    map[at].fitted_in = 0;
    map[at].offset = 0.0f;
  }
  uint listed = 0;
  for (uint a = 0; a < appended; ++a) listed = esoc_list_refits(map, map_mask, appended_slots[a], scan, refits, listed);
  counters[ESOC_C_MAP_SIZE] = size;
  counters[ESOC_C_MAP_MATCHED] = matched;
  counters[ESOC_C_MAP_APPENDED] = appended;
  counters[ESOC_C_MAP_DROP] = dropped;
  counters[ESOC_C_SPARSE] = sparse;
  counters[ESOC_C_REFITS] = listed;
}
