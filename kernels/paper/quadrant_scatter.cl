/* Quadrant scatter (paper 4.3.2, semantics step 3): fixed point, floor cut,
 * and one memory per quadrant, input order kept. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void quadrant_scatter(__global const float *restrict kept, float scale, int floor_fixed,
                                         __global int *restrict quadrants, __global uint *restrict counters) {
  uint n = counters[ESOC_C_KEPT];
  esoc_scatter s = {{0, 0, 0, 0}, {0, 0, 0, 0}, 0};
  for (uint i = 0; i < n; ++i) {
    esoc_p3i p;
    int q = esoc_scatter_point(esoc_load_p3f(kept, i), scale, floor_fixed, ESOC_QUAD_CAP, &s, &p);
    if (q >= 0) esoc_store_p3i(quadrants, (uint)q * ESOC_QUAD_CAP + s.count[q] - 1, p);
  }
  counters[ESOC_C_FLOOR] = s.floor_cut;
  for (int q = 0; q < 4; ++q) {
    counters[ESOC_C_QUAD_COUNT + q] = s.count[q];
    counters[ESOC_C_QUAD_DROP + q] = s.dropped[q];
  }
}
