/* The per-point pure functions of eSoC-SLAM, written once for every backend
 * (OpenCL kernels, CPU reference). docs/semantics.md fixes their semantics; the
 * stage loops that call them live in the kernels/ stage files and in
 * host/core/reference_stages.cpp. Float work must be compiled with contraction
 * off. */
#ifndef ESOC_POINT_H
#define ESOC_POINT_H

#include "esoc_compat.h"

typedef struct { float x, y, z; } esoc_p3f;
typedef struct { esoc_i32 x, y, z; } esoc_p3i;

/* Relative motion from the map's frame j to the current frame k (4.3.4). */
typedef struct { float diff_x, diff_y, sin_theta, cos_theta; } esoc_motion;

/* The same, as a full rigid motion p_k = R p_j + t (6-DoF mode, beyond the
 * paper): rows of [R | t]. */
typedef struct { float r00, r01, r02, tx, r10, r11, r12, ty, r20, r21, r22, tz; } esoc_rigid;

#define ESOC_SCOPE_KEEP 0
#define ESOC_SCOPE_NONFINITE 1
#define ESOC_SCOPE_OUT_OF_RANGE 2

/* Scope limiter (4.2.1): keep finite points whose 3D range is at most R.
 * The squared range avoids sqrt, which OpenCL does not round correctly. */
ESOC_FN int esoc_scope_class(float x, float y, float z, float max_range_sq) {
  /* & of ints, not &&: no branch per axis (C++ bools cast to int). */
  int finite = (int)esoc_isfinite(x) & (int)esoc_isfinite(y) & (int)esoc_isfinite(z);
  float r2 = x * x + y * y + z * z;
  int c = r2 <= max_range_sq ? ESOC_SCOPE_KEEP : ESOC_SCOPE_OUT_OF_RANGE;
  return finite ? c : ESOC_SCOPE_NONFINITE;
}

/* Decimation stride when more points are in scope than fit: keep every k-th. */
ESOC_FN esoc_u32 esoc_decimation_stride(esoc_u32 in_scope, esoc_u32 capacity) {
  return in_scope > capacity ? (in_scope + capacity - 1u) / capacity : 1u;
}

/* The scope limiter's stride for a raw scan (semantics step 2): 1 when the
 * whole scan fits the capacity, else from a pass counting the points in scope. */
ESOC_FN esoc_u32 esoc_scope_stride(ESOC_GLOBAL const float *raw, esoc_u32 n, float max_range_sq, esoc_u32 capacity) {
  if (n <= capacity) return 1u;
  esoc_u32 in_scope = 0;
  for (esoc_u32 i = 0; i < n; ++i)
    in_scope += esoc_scope_class(raw[3 * i], raw[3 * i + 1], raw[3 * i + 2], max_range_sq) == ESOC_SCOPE_KEEP;
  return esoc_decimation_stride(in_scope, capacity);
}

/* Quadrant scatter (4.3.2): metres to integer fixed point (mm by default). */
ESOC_FN esoc_p3i esoc_to_fixed(esoc_p3f p, float scale) {
  esoc_p3i r;
  r.x = esoc_round_to_int(p.x * scale);
  r.y = esoc_round_to_int(p.y * scale);
  r.z = esoc_round_to_int(p.z * scale);
  return r;
}

/* One axis of it: the floor cut needs only z. */
ESOC_FN esoc_i32 esoc_to_fixed_axis(float v, float scale) { return esoc_round_to_int(v * scale); }

/* Quadrant index 0..3 for Q1..Q4, decided on the integer coordinates. */
ESOC_FN int esoc_quadrant(esoc_p3i p) {
  if (p.x >= 0) return p.y >= 0 ? 0 : 3;
  return p.y >= 0 ? 1 : 2;
}

/* Quadrant scatter's counts over one scan (4.3.2, semantics step 3). */
typedef struct {
  esoc_u32 count[4];   /* points in each quadrant's memory */
  esoc_u32 dropped[4]; /* points a full quadrant could not take */
  esoc_u32 floor_cut;  /* points below the floor */
} esoc_scatter;

/* One kept point through the scatter: its fixed-point form in *p and the
 * quadrant whose memory takes it (at index count[q] - 1), or -1 when it is
 * below the floor or its quadrant holds `capacity` points already (counted
 * in *s either way). Input order is kept within each quadrant. */
ESOC_FN int esoc_scatter_point(esoc_p3f v, float scale, esoc_i32 floor_fixed, esoc_u32 capacity, esoc_scatter *s,
                               esoc_p3i *p) {
  *p = esoc_to_fixed(v, scale);
  if (p->z < floor_fixed) {
    ++s->floor_cut;
    return -1;
  }
  int q = esoc_quadrant(*p);
  if (s->count[q] == capacity) {
    ++s->dropped[q];
    return -1;
  }
  ++s->count[q];
  return q;
}

ESOC_FN esoc_i32 esoc_abs_diff(esoc_i32 a, esoc_i32 b) { return a > b ? a - b : b - a; }

/* Voxel filter (4.3.3): per-axis neighbourhood of the anchor, inclusive. */
ESOC_FN int esoc_is_neighbour(esoc_p3i anchor, esoc_p3i p, esoc_i32 radius) {
  return esoc_abs_diff(anchor.x, p.x) <= radius && esoc_abs_diff(anchor.y, p.y) <= radius &&
         esoc_abs_diff(anchor.z, p.z) <= radius;
}

/* Centroid of a voxel: 64-bit sums, integer division truncating toward zero. */
ESOC_FN esoc_p3i esoc_centroid(esoc_i64 sx, esoc_i64 sy, esoc_i64 sz, esoc_i64 count) {
  esoc_p3i r;
  r.x = (esoc_i32)(sx / count);
  r.y = (esoc_i32)(sy / count);
  r.z = (esoc_i32)(sz / count);
  return r;
}

/* Map init/update: fixed point back to metres. Multiply by the inverse scale,
 * never divide (OpenCL division is not correctly rounded). */
ESOC_FN esoc_p3f esoc_to_metres(esoc_p3i v, float inv_scale) {
  esoc_p3f r;
  r.x = (float)v.x * inv_scale;
  r.y = (float)v.y * inv_scale;
  r.z = (float)v.z * inv_scale;
  return r;
}

/* Map transform (4.3.4, semantics step 5): a point of frame j into frame k. */
ESOC_FN esoc_p3f esoc_transform(esoc_p3f p, esoc_motion m) {
  float tx = p.x - m.diff_x;
  float ty = p.y - m.diff_y;
  esoc_p3f r;
  r.x = m.cos_theta * tx + m.sin_theta * ty;
  r.y = m.cos_theta * ty - m.sin_theta * tx;
  r.z = p.z;
  return r;
}

/* 6-DoF map transform: evaluated left to right, contraction off. */
ESOC_FN esoc_p3f esoc_transform_rigid(esoc_p3f p, esoc_rigid m) {
  esoc_p3f r;
  r.x = m.r00 * p.x + m.r01 * p.y + m.r02 * p.z + m.tx;
  r.y = m.r10 * p.x + m.r11 * p.y + m.r12 * p.z + m.ty;
  r.z = m.r20 * p.x + m.r21 * p.y + m.r22 * p.z + m.tz;
  return r;
}

/* Map update (4.3.4): same voxel when every axis is within the tolerance. */
ESOC_FN int esoc_matches(esoc_p3f map_point, esoc_p3f v, float tolerance) {
  return esoc_fabsf(map_point.x - v.x) <= tolerance && esoc_fabsf(map_point.y - v.y) <= tolerance &&
         esoc_fabsf(map_point.z - v.z) <= tolerance;
}

#endif /* ESOC_POINT_H */
