/* Quadrant scatter (paper 4.3.2, semantics step 3): fixed point, floor cut,
 * and one memory per quadrant, input order kept. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void quadrant_scatter(__global const float *restrict kept, float scale, int floor_fixed,
                                         __global int *restrict quadrants, __global uint *restrict counters) {
  uint n = counters[ESOC_C_KEPT];
  uint count[4] = {0, 0, 0, 0};
  uint dropped[4] = {0, 0, 0, 0};
  uint floor_cut = 0;
  for (uint i = 0; i < n; ++i) {
    esoc_p3i p = esoc_to_fixed(esoc_load_p3f(kept, i), scale);
    if (p.z < floor_fixed) {
      ++floor_cut;
      continue;
    }
    int q = esoc_quadrant(p);
    if (count[q] < ESOC_QUAD_CAP) {
      esoc_store_p3i(quadrants, (uint)q * ESOC_QUAD_CAP + count[q], p);
      ++count[q];
    } else {
      ++dropped[q];
    }
  }
  counters[ESOC_C_FLOOR] = floor_cut;
  for (int q = 0; q < 4; ++q) {
    counters[ESOC_C_QUAD_COUNT + q] = count[q];
    counters[ESOC_C_QUAD_DROP + q] = dropped[q];
  }
}
