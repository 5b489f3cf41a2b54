/* Map update (paper 4.3.4 Map_update, semantics step 7): each new voxel
 * replaces the first map point within the tolerance (the newer view wins) or
 * is appended. Points appended earlier in this update are searched too. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void map_update(__global const int *restrict voxels, float inv_scale, float tolerance,
                                   __global float *restrict map, __global uint *restrict counters) {
  uint size = counters[ESOC_C_MAP_SIZE];
  uint matched = 0, appended = 0, dropped = 0;
#ifdef ESOC_ONCHIP
  __local float m_map[3 * ESOC_MAP_CAP]; /* map_memory of the paper */
  for (uint i = 0; i < 3 * size; ++i) m_map[i] = map[i];
#else
  __global float *m_map = map;
#endif
  for (uint q = 0; q < 4; ++q) {
    uint n = counters[ESOC_C_VOXEL_COUNT + q];
    for (uint v = 0; v < n; ++v) {
      esoc_p3f m = esoc_to_metres(esoc_load_p3i(voxels, q * ESOC_VOXEL_CAP + v), inv_scale);
      uint found = size;
      for (uint i = 0; i < size; ++i) {
        if (esoc_matches(ESOC_P3F_AT(m_map, i), m, tolerance)) {
          found = i;
          break;
        }
      }
      if (found < size) {
        ESOC_STORE_P3F(m_map, found, m);
        ++matched;
      } else if (size < ESOC_MAP_CAP) {
        ESOC_STORE_P3F(m_map, size, m);
        ++size;
        ++appended;
      } else {
        ++dropped;
      }
    }
  }
#ifdef ESOC_ONCHIP
  for (uint i = 0; i < 3 * size; ++i) map[i] = m_map[i];
#endif
  counters[ESOC_C_MAP_SIZE] = size;
  counters[ESOC_C_MAP_MATCHED] = matched;
  counters[ESOC_C_MAP_APPENDED] = appended;
  counters[ESOC_C_MAP_DROP] = dropped;
}
