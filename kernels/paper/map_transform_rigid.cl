/* 6-DoF map transform (beyond the paper; --transform 6dof): the full rigid
 * motion from the last triggered frame into the current one, for tilted or
 * hand-held sensors. Rows of [R | t] arrive as three float4. */
#include "common/esoc_kernel.h"

ESOC_TASK __kernel void map_transform_rigid(__global float *restrict map, float4 row0, float4 row1, float4 row2,
                                            __global const uint *restrict counters) {
  esoc_rigid m = esoc_rigid_from_rows(row0, row1, row2);
  uint size = counters[ESOC_C_MAP_SIZE];
  for (uint i = 0; i < size; ++i) esoc_store_p3f(map, i, esoc_transform_rigid(esoc_load_p3f(map, i), m));
}
