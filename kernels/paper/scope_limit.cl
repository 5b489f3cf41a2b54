/* Scope limiter (paper 4.2.1, semantics step 2). When the raw scan may hold
 * more points in scope than the input capacity, two passes: the first counts
 * them so that the second can decimate evenly (every k-th). When the whole
 * scan fits, one pass keeps every point in scope (the stride is 1 anyway). */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void scope_limit(__global const float *restrict raw, uint n, float max_range_sq,
                                    __global float *restrict kept, __global uint *restrict counters) {
  uint nonfinite = 0, out_of_range = 0, in_scope = 0;
  uint stride = esoc_scope_stride(raw, n, max_range_sq, ESOC_INPUT_CAP);
  uint seen = 0, out = 0;
  for (uint i = 0; i < n; ++i) {
    esoc_p3f p = esoc_load_p3f(raw, i);
    int c = esoc_scope_class(p.x, p.y, p.z, max_range_sq);
    nonfinite += c == ESOC_SCOPE_NONFINITE;
    out_of_range += c == ESOC_SCOPE_OUT_OF_RANGE;
    if (c != ESOC_SCOPE_KEEP) continue;
    if (seen % stride == 0) esoc_store_p3f(kept, out++, p);
    ++seen;
  }
  in_scope = seen;
  ESOC_STORE_SCOPE_COUNTERS(counters, n, nonfinite, out_of_range, in_scope, out);
}
