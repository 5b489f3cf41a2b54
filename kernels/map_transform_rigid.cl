/* 6-DoF map transform (beyond the paper; --transform 6dof): the full rigid
 * motion from the last triggered frame into the current one, for tilted or
 * hand-held sensors. Rows of [R | t] arrive as three float4. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void map_transform_rigid(__global float *restrict map, float4 row0, float4 row1, float4 row2,
                                            __global const uint *restrict counters) {
  esoc_rigid m;
  m.r00 = row0.x, m.r01 = row0.y, m.r02 = row0.z, m.tx = row0.w;
  m.r10 = row1.x, m.r11 = row1.y, m.r12 = row1.z, m.ty = row1.w;
  m.r20 = row2.x, m.r21 = row2.y, m.r22 = row2.z, m.tz = row2.w;
  uint size = counters[ESOC_C_MAP_SIZE];
  for (uint i = 0; i < size; ++i) esoc_store_p3f(map, i, esoc_transform_rigid(esoc_load_p3f(map, i), m));
}
