/* One algorithm, two languages: this header lets the per-point functions in
 * esoc_point.h compile unchanged as OpenCL C 1.2 (PoCL, aoc) and as C++17
 * (the CPU reference; Intel HLS components are C++ too). */
#ifndef ESOC_COMPAT_H
#define ESOC_COMPAT_H

#if defined(__OPENCL_C_VERSION__) || defined(__OPENCL_VERSION__)
#define ESOC_OPENCL 1
/* Contraction off before any per-point function (docs/semantics.md:
 * bit-exact across backends): OpenCL C contracts a * b + c into an FMA by
 * default, and the C++ reference is built with -ffp-contract=off. */
#pragma OPENCL FP_CONTRACT OFF
typedef short esoc_i16;
typedef ushort esoc_u16;
typedef int esoc_i32;
typedef uint esoc_u32;
typedef long esoc_i64; /* 64-bit in every OpenCL C dialect */
typedef ulong esoc_u64;
#define ESOC_U64(c) c##UL
#define ESOC_FN static inline
#define ESOC_GLOBAL __global /* the address space of a table the host allocates */
#define esoc_fabsf(v) fabs(v)
#define esoc_sqrtf(v) sqrt(v)
#define esoc_isfinite(v) isfinite(v)
#else
#include <cmath>
#include <cstdint>
typedef std::int16_t esoc_i16;
typedef std::uint16_t esoc_u16;
typedef std::int32_t esoc_i32;
typedef std::uint32_t esoc_u32;
typedef std::int64_t esoc_i64;
typedef std::uint64_t esoc_u64;
#define ESOC_U64(c) c##ULL
#define ESOC_FN static inline
#define ESOC_GLOBAL
#define esoc_fabsf(v) std::fabs(v)
#define esoc_sqrtf(v) std::sqrt(v)
#define esoc_isfinite(v) std::isfinite(v)
#ifdef __FAST_MATH__
#error "esoc-lam's bit-exact float semantics need IEEE arithmetic: do not build with -ffast-math"
#endif
#endif

/* Short loops whose iterations are to share one set of multipliers on the
 * FPGA (ESOC_ONE_AT_A_TIME) or to have a copy each (ESOC_UNROLLED): the
 * Cyclone V has 87 DSP blocks (docs/de1soc.md), and aoc and i++ may unroll
 * a loop of constant trip count unasked. A CPU has the multipliers, so there
 * both unroll. The arithmetic is the same either way. */
#if defined(INTELFPGA_CL) || defined(__INTELFPGA_COMPILER__)
#define ESOC_ONE_AT_A_TIME _Pragma("unroll 1")
#define ESOC_UNROLLED _Pragma("unroll")
#elif defined(ESOC_OPENCL)
#define ESOC_ONE_AT_A_TIME _Pragma("unroll")
#define ESOC_UNROLLED _Pragma("unroll")
#elif defined(__GNUC__) && !defined(__clang__)
/* GCC leaves a loop whose body holds a condition rolled unless asked. */
#define ESOC_ONE_AT_A_TIME _Pragma("GCC unroll 8")
#define ESOC_UNROLLED _Pragma("GCC unroll 8")
#else
#define ESOC_ONE_AT_A_TIME
#define ESOC_UNROLLED
#endif

/* semantics step 3: round half to even, for |v| < 2^31, from the truncating
 * float-to-int conversion: v minus its integer part is exact, and the tie rule
 * is a select. No libm call, no double logic on the FPGA, and no branches on
 * PoCL 3.1, which expands convert_int_rte and rint into branches
 * (docs/performance.md has the figure). The form for OpenCL C, i++ and
 * compilers other than GCC. */
ESOC_FN esoc_i32 esoc_round_by_truncation(float v) {
  esoc_i32 t = (esoc_i32)v;
  float f = v - (float)t; /* in (-1, 1) */
  esoc_i32 odd = t & 1;
  esoc_i32 up = (f > 0.5f) | ((f == 0.5f) & odd);
  esoc_i32 down = (f < -0.5f) | ((f == -0.5f) & odd);
  return t + up - down;
}

/* The same rounding. With GCC (the reference, the HLS shim) as rint in the
 * default rounding mode, which the host never changes: __builtin_irintf is
 * one conversion instruction (cvtps2dq on x86-64, eight floats wide in the
 * vectorised reference) as math functions need not set errno
 * (-fno-math-errno, kernels/CMakeLists.txt); GCC does not vectorise the
 * truncation form. */
ESOC_FN esoc_i32 esoc_round_to_int(float v) {
#if !defined(ESOC_OPENCL) && defined(__GNUC__) && !defined(__clang__)
  return __builtin_irintf(v);
#else
  return esoc_round_by_truncation(v);
#endif
}

#endif /* ESOC_COMPAT_H */
