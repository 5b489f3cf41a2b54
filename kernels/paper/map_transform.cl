/* Map transform (paper 4.3.4 Eq. 4-7, semantics step 5): every map point from
 * the frame of the last triggered scan into the current one. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void map_transform(__global float *restrict map, float diff_x, float diff_y, float sin_theta,
                                      float cos_theta, __global const uint *restrict counters) {
  esoc_motion m;
  m.diff_x = diff_x;
  m.diff_y = diff_y;
  m.sin_theta = sin_theta;
  m.cos_theta = cos_theta;
  uint size = counters[ESOC_C_MAP_SIZE];
  for (uint i = 0; i < size; ++i) esoc_store_p3f(map, i, esoc_transform(esoc_load_p3f(map, i), m));
}
