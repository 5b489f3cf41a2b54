/* Registration's planes (docs/registration.md): after a merge, the plane of
 * every map voxel in the 27 cells of a voxel the scan appended is fitted
 * again, each once (esoc_refit_around). Sequential over the appended voxels,
 * so the fits happen in one order on every device; each reads only keys and
 * points, which the fits do not change. */
#include "common/esoc_register.h"
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void hash_refit(__global const uint *restrict appended_slots, uint map_mask, uint scan,
                                   __global esoc_map_slot *restrict map, __global const uint *restrict counters) {
  uint appended = counters[ESOC_C_MAP_APPENDED];
  for (uint a = 0; a < appended; ++a) esoc_refit_around(map, map_mask, appended_slots[a], scan);
}
