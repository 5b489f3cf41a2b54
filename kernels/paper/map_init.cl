/* Map init (paper 4.3.4 Map_init, semantics step 6): the first scan's voxels,
 * Q1..Q4 in order, become the map. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void map_init(__global const int *restrict voxels, float inv_scale,
                                 __global float *restrict map, __global uint *restrict counters) {
  uint size = 0, dropped = 0;
  for (uint q = 0; q < 4; ++q) {
    uint n = counters[ESOC_C_VOXEL_COUNT + q];
    for (uint v = 0; v < n; ++v) {
      if (size == ESOC_MAP_CAP) {
        ++dropped;
        continue;
      }
      esoc_p3i p = esoc_load_p3i(voxels, q * ESOC_VOXEL_CAP + v);
      esoc_store_p3f(map, size++, esoc_to_metres(p, inv_scale));
    }
  }
  counters[ESOC_C_MAP_SIZE] = size;
  counters[ESOC_C_MAP_MATCHED] = 0;
  counters[ESOC_C_MAP_APPENDED] = size;
  counters[ESOC_C_MAP_DROP] = dropped;
}
