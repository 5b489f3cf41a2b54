/* Kernel-side glue: contraction off (docs/semantics.md: bit-exact across backends),
 * FPGA attributes only where aoc compiles, and packed 96-bit point access
 * (the paper's on-chip word: three 32-bit coordinates). */
#ifndef ESOC_KERNEL_H
#define ESOC_KERNEL_H

#pragma OPENCL FP_CONTRACT OFF

#include "esoc_counters.h"
#include "esoc_point.h"

#ifdef INTELFPGA_CL
/* Single work-item kernels: aoc pipelines their loops (one iteration per
 * clock where dependencies allow) instead of building an NDRange datapath. */
#define ESOC_TASK __attribute__((max_global_work_dim(0)))
#else
#define ESOC_TASK
#endif

/* ESOC_ONCHIP: the FPGA variant. The quadratic stages (voxel filter, map
 * update) work on on-chip copies of their inputs, as the paper's M10K
 * memories, reading DDR once instead of once per comparison. On by default
 * for aoc; -DESOC_ONCHIP=1 builds the same variant for PoCL, so that CI runs
 * the FPGA code path too. */
#if defined(INTELFPGA_CL) && !defined(ESOC_ONCHIP)
#define ESOC_ONCHIP 1
#endif

/* A packed point from any address space (the FPGA variant reads __local). */
#define ESOC_P3I_AT(b, i) ((esoc_p3i){(b)[3 * (i)], (b)[3 * (i) + 1], (b)[3 * (i) + 2]})
#define ESOC_P3F_AT(b, i) ((esoc_p3f){(b)[3 * (i)], (b)[3 * (i) + 1], (b)[3 * (i) + 2]})
#define ESOC_STORE_P3F(b, i, p) ((b)[3 * (i)] = (p).x, (b)[3 * (i) + 1] = (p).y, (b)[3 * (i) + 2] = (p).z)

/* Capacities are build-time constants so that aoc can size on-chip memory;
 * the host passes them with -D when it builds the program. */
#ifndef ESOC_INPUT_CAP
#error "ESOC_INPUT_CAP must be defined when building the kernels"
#endif
#ifndef ESOC_QUAD_CAP
#error "ESOC_QUAD_CAP must be defined when building the kernels"
#endif
#ifndef ESOC_VOXEL_CAP
#error "ESOC_VOXEL_CAP must be defined when building the kernels"
#endif
#ifndef ESOC_MAP_CAP
#error "ESOC_MAP_CAP must be defined when building the kernels"
#endif

/* The raw points a hash_points work-item decides: one unless the host asks
 * for a run (on a CPU device, kernels/hash/hash_points.cl); a constant, so
 * that the loop over them has a known length to vectorise. */
#ifndef ESOC_POINTS_PER_ITEM
#define ESOC_POINTS_PER_ITEM 1u
#endif

ESOC_FN esoc_p3f esoc_load_p3f(__global const float *b, uint i) {
  esoc_p3f p;
  p.x = b[3 * i];
  p.y = b[3 * i + 1];
  p.z = b[3 * i + 2];
  return p;
}

ESOC_FN void esoc_store_p3f(__global float *b, uint i, esoc_p3f p) {
  b[3 * i] = p.x;
  b[3 * i + 1] = p.y;
  b[3 * i + 2] = p.z;
}

/* A rigid motion passed as kernel arguments: the rows of [R | t] as float4. */
ESOC_FN esoc_rigid esoc_rigid_from_rows(float4 row0, float4 row1, float4 row2) {
  esoc_rigid m;
  m.r00 = row0.x, m.r01 = row0.y, m.r02 = row0.z, m.tx = row0.w;
  m.r10 = row1.x, m.r11 = row1.y, m.r12 = row1.z, m.ty = row1.w;
  m.r20 = row2.x, m.r21 = row2.y, m.r22 = row2.z, m.tz = row2.w;
  return m;
}

ESOC_FN esoc_p3i esoc_load_p3i(__global const int *b, uint i) {
  esoc_p3i p;
  p.x = b[3 * i];
  p.y = b[3 * i + 1];
  p.z = b[3 * i + 2];
  return p;
}

ESOC_FN void esoc_store_p3i(__global int *b, uint i, esoc_p3i p) {
  b[3 * i] = p.x;
  b[3 * i + 1] = p.y;
  b[3 * i + 2] = p.z;
}

#endif /* ESOC_KERNEL_H */
