/* Registration (docs/registration.md): one iteration's normal equations at
 * a pose. register_rows is data-parallel, one work-item per scan point, each
 * writing its fixed-point row (esoc_reg_row); register_sum adds the rows in
 * 64-bit integers, whose sum is the same in any order. The host solves the
 * system and launches the next iteration. */
#include "common/esoc_register.h"
#include "common/esoc_kernel.h"

__kernel void register_rows(__global const float *restrict points, uint n, float4 row0, float4 row1, float4 row2,
                            __global const esoc_map_slot *restrict map, uint map_mask, float inv_leaf,
                            float max_dist_sq, float kernel_sq, __global long *restrict rows) {
  uint i = get_global_id(0);
  if (i >= n) return;
  esoc_reg_row(esoc_load_p3f(points, i), esoc_rigid_from_rows(row0, row1, row2), map, map_mask, inv_leaf,
               max_dist_sq, kernel_sq, rows + (ulong)i * ESOC_REG_TERMS);
}

ESOC_TASK __kernel void register_sum(__global const long *restrict rows, uint n, __global long *restrict system) {
  long sum[ESOC_REG_TERMS];
  for (uint k = 0; k < ESOC_REG_TERMS; ++k) sum[k] = 0;
  for (uint i = 0; i < n; ++i)
    for (uint k = 0; k < ESOC_REG_TERMS; ++k) sum[k] += rows[(ulong)i * ESOC_REG_TERMS + k];
  for (uint k = 0; k < ESOC_REG_TERMS; ++k) system[k] = sum[k];
}
