/* Hash engine, step 3: each voxel of the scan with at least `min_points`
 * points (fewer: a lone outlier's, counted as sparse), in first-seen order,
 * is added to the world-frame map table as its centroid, unless the map holds
 * its key already: then the first view stays (under dead reckoning the
 * earliest view of a place carries the least drift; README, hash engine
 * semantics). Cost
 * linear in the scan's voxels, whatever the map's size. The scan table is
 * cleared behind, so the next scan starts empty. */
#include "common/esoc_hash.h"
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void hash_merge(__global esoc_scan_slot *restrict table, __global const esoc_voxel_sum *restrict sums,
                                   float inv_scale, uint min_points, uint map_mask, uint map_capacity,
                                   __global esoc_map_slot *restrict map, __global uint *restrict counters) {
  uint voxels = counters[ESOC_C_SCAN_VOXELS];
  uint size = counters[ESOC_C_MAP_SIZE];
  uint matched = 0, appended = 0, dropped = 0, sparse = 0;
  for (uint v = 0; v < voxels; ++v) {
    __global const esoc_voxel_sum *s = sums + v;
    ulong key = table[s->slot].key;
    table[s->slot].key = ESOC_EMPTY_KEY;
    if (s->count < min_points) {
      sparse += s->count;
      continue;
    }
    uint at = esoc_first_slot(key, map_mask);
    while (map[at].key != ESOC_EMPTY_KEY && map[at].key != key) at = esoc_next_slot(at, map_mask);
    if (map[at].key == key) {
      ++matched;
      continue;
    }
    if (size == map_capacity) {
      ++dropped;
      continue;
    }
    esoc_p3f m = esoc_to_metres(esoc_centroid(s->sx, s->sy, s->sz, s->count), inv_scale);
    map[at].key = key;
    ++size;
    ++appended;
    map[at].x = m.x;
    map[at].y = m.y;
    map[at].z = m.z;
  }
  counters[ESOC_C_MAP_SIZE] = size;
  counters[ESOC_C_MAP_MATCHED] = matched;
  counters[ESOC_C_MAP_APPENDED] = appended;
  counters[ESOC_C_MAP_DROP] = dropped;
  counters[ESOC_C_SPARSE] = sparse;
}
