/* Voxel filter (paper 4.3.3, semantics step 4) for one quadrant. The host
 * launches it once per quadrant; the launches share no data, so a device with
 * an out-of-order queue runs them concurrently, as the paper's four
 * voxel_quadrant instances. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void voxel_filter(__global const int *restrict quadrants, uint q, int radius,
                                     __global int *restrict voxels, __global uint *restrict counters) {
  uint n = counters[ESOC_C_QUAD_COUNT + q];
  __global const int *src = quadrants + (size_t)q * ESOC_QUAD_CAP * 3;
  __global int *out = voxels + (size_t)q * ESOC_VOXEL_CAP * 3;
#ifdef ESOC_ONCHIP
  __local int pts[3 * ESOC_QUAD_CAP]; /* mem_quadrant_i of the paper */
  for (uint i = 0; i < 3 * n; ++i) pts[i] = src[i];
#else
  __global const int *pts = src;
#endif
  uchar consumed[ESOC_QUAD_CAP];
  for (uint i = 0; i < n; ++i) consumed[i] = 0;

  uint emitted = 0, dropped = 0;
  for (uint a = 0; a < n; ++a) {
    if (consumed[a]) continue;
    if (emitted == ESOC_VOXEL_CAP) {
      ++dropped; /* never consumed: lost to the voxel capacity */
      continue;
    }
    consumed[a] = 1;
    esoc_p3i anchor = ESOC_P3I_AT(pts, a);
    long sx = anchor.x, sy = anchor.y, sz = anchor.z, count = 1;
    for (uint b = a + 1; b < n; ++b) {
      if (consumed[b]) continue;
      esoc_p3i p = ESOC_P3I_AT(pts, b);
      if (esoc_is_neighbour(anchor, p, radius)) {
        sx += p.x;
        sy += p.y;
        sz += p.z;
        ++count;
        consumed[b] = 1;
      }
    }
    esoc_store_p3i(out, emitted++, esoc_centroid(sx, sy, sz, count));
  }
  counters[ESOC_C_VOXEL_COUNT + q] = emitted;
  counters[ESOC_C_VOXEL_DROP + q] = dropped;
}
