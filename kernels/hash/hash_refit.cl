/* Registration's planes (docs/registration.md): after a merge, the plane of
 * every map voxel the merge listed (those in the 27 cells of a voxel it
 * appended, each once) is fitted again, a work-item each over a fixed
 * number of work-items. A fit reads only keys and points, which no fit
 * changes, and writes its own slot's plane, so the fits may run in any
 * order and at once, and give the same planes. */
#include "common/esoc_register.h"
#include "common/esoc_kernel.h"

__kernel void hash_refit(__global const uint *restrict refits, uint map_mask, __global esoc_map_slot *restrict map,
                         __global const uint *restrict counters) {
  uint n = counters[ESOC_C_REFITS];
  for (uint i = get_global_id(0); i < n; i += get_global_size(0)) esoc_fit_plane(map, map_mask, refits[i]);
}
