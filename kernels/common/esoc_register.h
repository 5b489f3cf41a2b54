/* Scan-to-map registration's per-point functions (docs/registration.md):
 * the plane fitted to a map voxel's neighbourhood, the correspondence of a
 * scan point among the map's voxels, and its point-to-plane row of the normal
 * equations in fixed point. Shared by the kernels (kernels/hash/) and the CPU
 * reference, so that both build the same system bit for bit: every term is
 * rounded to a 64-bit integer before it is summed, and integer sums do not
 * depend on their order. */
#ifndef ESOC_REGISTER_H
#define ESOC_REGISTER_H

#include "esoc_hash.h"

/* One point's row: the upper triangle of J^T W J (21 terms, row by row), J^T W r
 * (6), W r^2 and the correspondence count. J is d r / d (translation, rotation)
 * of the world-frame update, rotation about the sensor's position. */
#define ESOC_REG_TERMS 29
#define ESOC_REG_G 21
#define ESOC_REG_E 27
#define ESOC_REG_N 28
/* The fixed-point unit of every term but the count: 2^24. A term is at most
 * the square of the lever arm (the range, under 2^8 m), so a sum over 2^15
 * points stays below 2^63. */
#define ESOC_REG_ONE 16777216.0f
/* A normal's components in units of 1/32767. */
#define ESOC_NORMAL_ONE 32767.0f
/* A neighbourhood is a plane when it has at least this many voxels and its
 * least spread (the smallest eigenvalue of its covariance) is at most this
 * share of the middle one. */
#define ESOC_PLANE_MIN_VOXELS 5
#define ESOC_PLANE_FLATNESS 0.1f
#define ESOC_POWER_STEPS 16

/* round half to even of |v| < 2^62, from the truncating conversion (see
 * esoc_round_by_truncation): v - t is exact, as t is v's integer part. With
 * GCC as llrint in the default rounding mode, one instruction (see
 * esoc_round_to_int): the 28 roundings are most of a row's cost. */
ESOC_FN esoc_i64 esoc_round_to_i64(float v) {
#if !defined(ESOC_OPENCL) && defined(__GNUC__) && !defined(__clang__)
  return __builtin_llrintf(v);
#else
  esoc_i64 t = (esoc_i64)v;
  float f = v - (float)t;
  esoc_i64 odd = t & 1;
  esoc_i64 up = (esoc_i64)((f > 0.5f) | ((f == 0.5f) & (int)odd));
  esoc_i64 down = (esoc_i64)((f < -0.5f) | ((f == -0.5f) & (int)odd));
  return t + up - down;
#endif
}

ESOC_FN float esoc_dot(esoc_p3f a, esoc_p3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

ESOC_FN esoc_p3f esoc_sub(esoc_p3f a, esoc_p3f b) {
  esoc_p3f d;
  d.x = a.x - b.x;
  d.y = a.y - b.y;
  d.z = a.z - b.z;
  return d;
}

ESOC_FN esoc_p3f esoc_cross(esoc_p3f a, esoc_p3f b) {
  esoc_p3f c;
  c.x = a.y * b.z - a.z * b.y;
  c.y = a.z * b.x - a.x * b.z;
  c.z = a.x * b.y - a.y * b.x;
  return c;
}

ESOC_FN esoc_p3f esoc_slot_point(ESOC_GLOBAL const esoc_map_slot *s) {
  esoc_p3f p;
  p.x = s->x;
  p.y = s->y;
  p.z = s->z;
  return p;
}

/* A symmetric 3x3 matrix: xx, xy, xz, yy, yz, zz. */
typedef struct { float xx, xy, xz, yy, yz, zz; } esoc_sym3;

ESOC_FN esoc_p3f esoc_sym3_apply(esoc_sym3 m, esoc_p3f v) {
  esoc_p3f r;
  r.x = m.xx * v.x + m.xy * v.y + m.xz * v.z;
  r.y = m.xy * v.x + m.yy * v.y + m.yz * v.z;
  r.z = m.xz * v.x + m.yz * v.y + m.zz * v.z;
  return r;
}

/* Fits the plane of the map voxel in slot `at`: the covariance of the voxels
 * in its 27 cells (about the voxel itself, so that the float sums stay small),
 * whose least eigenvector is the normal. Found by ESOC_POWER_STEPS steps of
 * the power method on trace * I - C (largest eigenvector = C's least; each
 * step rescaled by its largest component), from the axis of least spread;
 * only +, -, *, / and one sqrt, each rounded the IEEE way on every backend. */
ESOC_FN void esoc_fit_plane(ESOC_GLOBAL esoc_map_slot *map, esoc_u32 mask, esoc_u32 at) {
  esoc_p3f c = esoc_slot_point(map + at);
  esoc_u64 key = map[at].key;
  float n = 0.0f, sx = 0.0f, sy = 0.0f, sz = 0.0f;
  esoc_sym3 s2 = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  for (esoc_i32 d = 0; d < 27; ++d) {
    esoc_u64 other = esoc_offset_key(key, d / 9 - 1, d / 3 % 3 - 1, d % 3 - 1);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other) continue;
    esoc_p3f p = esoc_sub(esoc_slot_point(map + slot), c);
    n += 1.0f;
    sx += p.x;
    sy += p.y;
    sz += p.z;
    s2.xx += p.x * p.x;
    s2.xy += p.x * p.y;
    s2.xz += p.x * p.z;
    s2.yy += p.y * p.y;
    s2.yz += p.y * p.z;
    s2.zz += p.z * p.z;
  }
  map[at].nx = map[at].ny = map[at].nz = 0;
  map[at].planar = 0;
  if (n < (float)ESOC_PLANE_MIN_VOXELS) return;
  float inv_n = 1.0f / n, mx = sx * inv_n, my = sy * inv_n, mz = sz * inv_n;
  esoc_sym3 cov;
  cov.xx = s2.xx * inv_n - mx * mx;
  cov.xy = s2.xy * inv_n - mx * my;
  cov.xz = s2.xz * inv_n - mx * mz;
  cov.yy = s2.yy * inv_n - my * my;
  cov.yz = s2.yz * inv_n - my * mz;
  cov.zz = s2.zz * inv_n - mz * mz;
  float trace = cov.xx + cov.yy + cov.zz;
  if (!(trace > 0.0f)) return;
  esoc_sym3 m = cov;
  m.xx = trace - cov.xx;
  m.yy = trace - cov.yy;
  m.zz = trace - cov.zz;
  m.xy = -cov.xy;
  m.xz = -cov.xz;
  m.yz = -cov.yz;
  esoc_p3f v;
  v.x = (float)((cov.xx <= cov.yy) & (cov.xx <= cov.zz));
  v.y = (float)((v.x == 0.0f) & (cov.yy <= cov.zz));
  v.z = (float)((v.x == 0.0f) & (v.y == 0.0f));
  for (esoc_i32 k = 0; k < ESOC_POWER_STEPS; ++k) {
    v = esoc_sym3_apply(m, v);
    float big = esoc_fabsf(v.x) > esoc_fabsf(v.y) ? esoc_fabsf(v.x) : esoc_fabsf(v.y);
    big = esoc_fabsf(v.z) > big ? esoc_fabsf(v.z) : big;
    if (!(big > 0.0f)) return;
    v.x = v.x / big;
    v.y = v.y / big;
    v.z = v.z / big;
  }
  float len = esoc_sqrtf(esoc_dot(v, v));
  v.x = v.x / len;
  v.y = v.y / len;
  v.z = v.z / len;
  /* The other two eigenvalues from the trace and the trace of C^2. */
  float least = esoc_dot(v, esoc_sym3_apply(cov, v));
  float sum = trace - least;
  float squares = cov.xx * cov.xx + cov.yy * cov.yy + cov.zz * cov.zz +
                  2.0f * (cov.xy * cov.xy + cov.xz * cov.xz + cov.yz * cov.yz) - least * least;
  float gap_sq = 2.0f * squares - sum * sum; /* (l1 - l2)^2 */
  float middle = 0.5f * (sum - esoc_sqrtf(gap_sq > 0.0f ? gap_sq : 0.0f));
  map[at].nx = (esoc_i16)esoc_round_to_int(v.x * ESOC_NORMAL_ONE);
  map[at].ny = (esoc_i16)esoc_round_to_int(v.y * ESOC_NORMAL_ONE);
  map[at].nz = (esoc_i16)esoc_round_to_int(v.z * ESOC_NORMAL_ONE);
  map[at].planar = (esoc_u16)(least <= ESOC_PLANE_FLATNESS * middle);
}

/* Refits every plane a new voxel changed: those of the voxels in its 27
 * cells, each once per scan (`scan` marks the ones done). */
ESOC_FN void esoc_refit_around(ESOC_GLOBAL esoc_map_slot *map, esoc_u32 mask, esoc_u32 at, esoc_u32 scan) {
  esoc_u64 key = map[at].key;
  for (esoc_i32 d = 0; d < 27; ++d) {
    esoc_u64 other = esoc_offset_key(key, d / 9 - 1, d / 3 % 3 - 1, d % 3 - 1);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other || map[slot].fitted_in == scan) continue;
    esoc_fit_plane(map, mask, slot);
    map[slot].fitted_in = scan;
  }
}

/* The slot of the map voxel with a plane for the world point q: the voxel
 * of q's own cell when it has a plane (the common case, one probe), else the
 * nearest among the other 7 of the 2 x 2 x 2 cells around the cell corner
 * nearest to q (they hold every voxel within half a cell of q on each axis);
 * within sqrt(search_sq), mask + 1 when there is none. The first in cell
 * order wins a tie. */
ESOC_FN esoc_u32 esoc_reg_match(ESOC_GLOBAL const esoc_map_slot *map, esoc_u32 mask, esoc_p3f q, float inv_leaf,
                                float search_sq) {
  esoc_u32 none = mask + 1u, best = none;
  esoc_u64 key = esoc_voxel_key(q, inv_leaf);
  if (key == ESOC_EMPTY_KEY) return none;
  float fx = q.x * inv_leaf, fy = q.y * inv_leaf, fz = q.z * inv_leaf;
  esoc_i32 dx = fx - (float)esoc_floor_to_int(fx) < 0.5f ? -1 : 1;
  esoc_i32 dy = fy - (float)esoc_floor_to_int(fy) < 0.5f ? -1 : 1;
  esoc_i32 dz = fz - (float)esoc_floor_to_int(fz) < 0.5f ? -1 : 1;
  float best_sq = search_sq;
  for (esoc_i32 d = 0; d < 8; ++d) {
    esoc_u64 other = esoc_offset_key(key, (d & 4) ? dx : 0, (d & 2) ? dy : 0, (d & 1) ? dz : 0);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other || !map[slot].planar) continue;
    esoc_p3f e = esoc_sub(q, esoc_slot_point(map + slot));
    float dist_sq = esoc_dot(e, e);
    int better = best == none ? dist_sq <= best_sq : dist_sq < best_sq;
    best_sq = better ? dist_sq : best_sq;
    best = better ? slot : best;
    if (d == 0 && best != none) break;
  }
  return best;
}

/* One scan point's row (ESOC_REG_TERMS terms) at the pose `pose`: its world
 * point q, the nearest plane within the correspondence distance
 * sqrt(max_dist_sq), the residual r = n . (q - m) to that voxel's point m
 * along its normal n (at most the same distance), the Geman-McClure weight
 * w = (k^2 / (k^2 + r^2))^2 for the kernel width k (`kernel_sq` = k^2), and
 * J = (n, a x n) with a = q - t the lever arm from the sensor. All zero
 * without a correspondence. */
ESOC_FN void esoc_reg_row(esoc_p3f p, esoc_rigid pose, ESOC_GLOBAL const esoc_map_slot *map, esoc_u32 mask,
                          float inv_leaf, float max_dist_sq, float kernel_sq, ESOC_GLOBAL esoc_i64 *row) {
  esoc_p3f q = esoc_transform_rigid(p, pose);
  esoc_u32 slot = esoc_in_world(q) ? esoc_reg_match(map, mask, q, inv_leaf, max_dist_sq) : mask + 1u;
  esoc_p3f n;
  n.x = n.y = n.z = 0.0f;
  float r = 0.0f;
  if (slot <= mask) {
    n.x = (float)map[slot].nx / ESOC_NORMAL_ONE;
    n.y = (float)map[slot].ny / ESOC_NORMAL_ONE;
    n.z = (float)map[slot].nz / ESOC_NORMAL_ONE;
    r = esoc_dot(n, esoc_sub(q, esoc_slot_point(map + slot)));
  }
  if (slot > mask || r * r > max_dist_sq) {
    for (esoc_i32 k = 0; k < ESOC_REG_TERMS; ++k) row[k] = 0;
    return;
  }
  float k = kernel_sq / (kernel_sq + r * r);
  float w = k * k;
  esoc_p3f t;
  t.x = pose.tx;
  t.y = pose.ty;
  t.z = pose.tz;
  esoc_p3f arm = esoc_cross(esoc_sub(q, t), n);
  float j[6];
  j[0] = n.x;
  j[1] = n.y;
  j[2] = n.z;
  j[3] = arm.x;
  j[4] = arm.y;
  j[5] = arm.z;
  esoc_i32 at = 0;
  for (esoc_i32 a = 0; a < 6; ++a) {
    float wa = w * j[a];
    for (esoc_i32 b = a; b < 6; ++b) row[at++] = esoc_round_to_i64(wa * j[b] * ESOC_REG_ONE);
    row[ESOC_REG_G + a] = esoc_round_to_i64(wa * r * ESOC_REG_ONE);
  }
  row[ESOC_REG_E] = esoc_round_to_i64(w * r * r * ESOC_REG_ONE);
  row[ESOC_REG_N] = 1;
}

#endif /* ESOC_REGISTER_H */
