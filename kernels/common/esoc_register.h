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
/* Where the term (a, b), a <= b, of that upper triangle is in the row. */
ESOC_FN esoc_i32 esoc_reg_h_index(esoc_i32 a, esoc_i32 b) { return 6 * a - a * (a - 1) / 2 + (b - a); }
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

ESOC_FN esoc_p3f esoc_slot_point(ESOC_GLOBAL const esoc_map_slot *s) {
  esoc_p3f p;
  p.x = s->x;
  p.y = s->y;
  p.z = s->z;
  return p;
}

/* The products of the plane fit and of a row that run once per fit or per
 * point, written as loops whose iterations share their multipliers on the
 * FPGA (ESOC_ONE_AT_A_TIME; docs/de1soc.md, the DSP budget): vectors as
 * float[3], symmetric 3x3 matrices as their six terms xx, xy, xz, yy, yz, zz.
 * Sums run in the order the straight-line form has, from zero. */
ESOC_FN float esoc_dot_shared(const float *a, const float *b) {
  float s = 0.0f;
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i) s += a[i] * b[i];
  return s;
}

/* a x b, a component at a time. */
ESOC_FN void esoc_cross_shared(const float *a, const float *b, float *out) {
  const esoc_i32 next[3] = {1, 2, 0}, last[3] = {2, 0, 1};
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i) out[i] = a[next[i]] * b[last[i]] - a[last[i]] * b[next[i]];
}

/* m v for the symmetric m, a row at a time. */
ESOC_FN void esoc_sym3_apply(const float *m, const float *v, float *out) {
  const esoc_i32 term[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5}; /* (row, column) -> term */
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i)
    out[i] = m[term[3 * i]] * v[0] + m[term[3 * i + 1]] * v[1] + m[term[3 * i + 2]] * v[2];
}

/* The axis (0, 1, 2: x, y, z) nearest a unit vector's direction. */
ESOC_FN esoc_i32 esoc_normal_axis(const float *v) {
  float x = esoc_fabsf(v[0]), y = esoc_fabsf(v[1]), z = esoc_fabsf(v[2]);
  return ((x >= y) & (x >= z)) ? 0 : (y >= z ? 1 : 2);
}

/* Fits the plane of the map voxel in slot `at`: the covariance of the voxels
 * in its 27 cells (about the voxel itself, so that the float sums stay small),
 * whose least eigenvector is the normal. Found by ESOC_POWER_STEPS steps of
 * the power method on trace * I - C (largest eigenvector = C's least; each
 * step rescaled by its largest component), from the axis of least spread;
 * only +, -, *, / and one sqrt, each rounded the IEEE way on every backend.
 * The plane passes through the mean of the voxel's point and those of its
 * two neighbours along the normal's axis, not through the voxel's own
 * point: a noisy surface that a voxel face cuts leaves each side's point
 * off the surface, on its own side, by as much as its points spread across
 * the face, and scans that see the surface at another angle spread
 * otherwise. Measured to the voxel's point, those scans' points pull
 * towards the side they fall on more of. The whole neighbourhood's mean
 * would also take in the surfaces beside it, a kerb beside a road's voxel
 * (docs/registration.md). */
ESOC_FN void esoc_fit_plane(ESOC_GLOBAL esoc_map_slot *map, esoc_u32 mask, esoc_u32 at) {
  const esoc_i32 row_of[6] = {0, 0, 0, 1, 1, 2}, column_of[6] = {0, 1, 2, 1, 2, 2};
  esoc_p3f c = esoc_slot_point(map + at);
  esoc_u64 key = map[at].key;
  float n = 0.0f, s1[3] = {0.0f, 0.0f, 0.0f}, s2[6] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  for (esoc_i32 d = 0; d < 27; ++d) {
    esoc_u64 other = esoc_offset_key(key, d / 9 - 1, d / 3 % 3 - 1, d % 3 - 1);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other) continue;
    esoc_p3f p = esoc_sub(esoc_slot_point(map + slot), c);
    n += 1.0f;
    s1[0] += p.x;
    s1[1] += p.y;
    s1[2] += p.z;
    s2[0] += p.x * p.x;
    s2[1] += p.x * p.y;
    s2[2] += p.x * p.z;
    s2[3] += p.y * p.y;
    s2[4] += p.y * p.z;
    s2[5] += p.z * p.z;
  }
  map[at].nx = map[at].ny = map[at].nz = 0;
  map[at].offset = 0.0f;
  if (n < (float)ESOC_PLANE_MIN_VOXELS) return;
  float inv_n = 1.0f / n, mean[3], cov[6];
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i) mean[i] = s1[i] * inv_n;
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 e = 0; e < 6; ++e) cov[e] = s2[e] * inv_n - mean[row_of[e]] * mean[column_of[e]];
  float trace = cov[0] + cov[3] + cov[5];
  if (!(trace > 0.0f)) return;
  float m[6] = {trace - cov[0], -cov[1], -cov[2], trace - cov[3], -cov[4], trace - cov[5]};
  float v[3];
  v[0] = (float)((cov[0] <= cov[3]) & (cov[0] <= cov[5]));
  v[1] = (float)((v[0] == 0.0f) & (cov[3] <= cov[5]));
  v[2] = (float)((v[0] == 0.0f) & (v[1] == 0.0f));
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 k = 0; k < ESOC_POWER_STEPS; ++k) {
    float u[3];
    esoc_sym3_apply(m, v, u);
    float big = esoc_fabsf(u[0]) > esoc_fabsf(u[1]) ? esoc_fabsf(u[0]) : esoc_fabsf(u[1]);
    big = esoc_fabsf(u[2]) > big ? esoc_fabsf(u[2]) : big;
    if (!(big > 0.0f)) return;
    v[0] = u[0] / big;
    v[1] = u[1] / big;
    v[2] = u[2] / big;
  }
  float len = esoc_sqrtf(esoc_dot_shared(v, v));
  v[0] = v[0] / len;
  v[1] = v[1] / len;
  v[2] = v[2] / len;
  /* The other two eigenvalues from the trace and the trace of C^2. */
  float cv[3];
  esoc_sym3_apply(cov, v, cv);
  float least = esoc_dot_shared(v, cv);
  float sum = trace - least, diagonal = 0.0f, off_diagonal = 0.0f;
  const esoc_i32 diagonal_term[3] = {0, 3, 5}, off_diagonal_term[3] = {1, 2, 4};
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i) {
    diagonal += cov[diagonal_term[i]] * cov[diagonal_term[i]];
    off_diagonal += cov[off_diagonal_term[i]] * cov[off_diagonal_term[i]];
  }
  float squares = diagonal + 2.0f * off_diagonal - least * least;
  float gap_sq = 2.0f * squares - sum * sum; /* (l1 - l2)^2 */
  float middle = 0.5f * (sum - esoc_sqrtf(gap_sq > 0.0f ? gap_sq : 0.0f));
  esoc_i16 normal[3];
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 i = 0; i < 3; ++i) normal[i] = (esoc_i16)esoc_round_to_int(v[i] * ESOC_NORMAL_ONE);
  if (!(least <= ESOC_PLANE_FLATNESS * middle)) return;
  map[at].nx = normal[0];
  map[at].ny = normal[1];
  map[at].nz = normal[2];
  esoc_i32 axis = esoc_normal_axis(v);
  float across[3] = {0.0f, 0.0f, 0.0f}, sides = 1.0f; /* the voxel's own point is at 0 */
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 side = -1; side <= 1; side += 2) {
    esoc_u64 other = esoc_offset_key(key, axis == 0 ? side : 0, axis == 1 ? side : 0, axis == 2 ? side : 0);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other) continue;
    esoc_p3f p = esoc_sub(esoc_slot_point(map + slot), c);
    across[0] += p.x;
    across[1] += p.y;
    across[2] += p.z;
    sides += 1.0f;
  }
  map[at].offset = esoc_dot_shared(v, across) / sides;
}

/* Lists the voxels in the 27 cells of a new voxel, whose planes it changed,
 * each once per scan (`scan` marks the ones listed): their slots go to
 * list[n], list[n + 1], ...; returns the new count. A scan lists each map
 * voxel at most once, so the list never outgrows the map. */
ESOC_FN esoc_u32 esoc_list_refits(ESOC_GLOBAL esoc_map_slot *map, esoc_u32 mask, esoc_u32 at, esoc_u32 scan,
                                  ESOC_GLOBAL esoc_u32 *list, esoc_u32 n) {
  esoc_u64 key = map[at].key;
  for (esoc_i32 d = 0; d < 27; ++d) {
    esoc_u64 other = esoc_offset_key(key, d / 9 - 1, d / 3 % 3 - 1, d % 3 - 1);
    if (other == ESOC_EMPTY_KEY) continue;
    esoc_u32 slot = esoc_map_find(map, other, mask);
    if (map[slot].key != other || (esoc_u32)map[slot].fitted_in == scan) continue;
    map[slot].fitted_in = (esoc_u16)scan;
    list[n++] = slot;
  }
  return n;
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
    if (map[slot].key != other || !esoc_has_plane(map + slot)) continue;
    esoc_p3f e = esoc_sub(q, esoc_slot_point(map + slot));
    float dist_sq = esoc_dot(e, e);
    int better = best == none ? dist_sq <= best_sq : dist_sq < best_sq;
    best_sq = better ? dist_sq : best_sq;
    best = better ? slot : best;
    if (d == 0 && best != none) break;
  }
  return best;
}

/* q's distance along the voxel's normal n to its plane, m: n . (q - m) - o,
 * m the voxel's point and o the plane's offset from it. */
ESOC_FN float esoc_plane_residual(ESOC_GLOBAL const esoc_map_slot *s, esoc_p3f n, esoc_p3f q) {
  return esoc_dot(n, esoc_sub(q, esoc_slot_point(s))) - s->offset;
}

/* One scan point's row (ESOC_REG_TERMS terms) at the pose `pose`: its world
 * point q, the nearest plane within the correspondence distance
 * sqrt(max_dist_sq), the residual r to that voxel's plane along its normal n
 * (esoc_plane_residual; at most the same distance), the Geman-McClure weight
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
    r = esoc_plane_residual(map + slot, n, q);
  }
  if (slot > mask || r * r > max_dist_sq) {
    for (esoc_i32 k = 0; k < ESOC_REG_TERMS; ++k) row[k] = 0;
    return;
  }
  float k = kernel_sq / (kernel_sq + r * r);
  float w = k * k;
  float j[6], lever[3];
  j[0] = n.x;
  j[1] = n.y;
  j[2] = n.z;
  lever[0] = q.x - pose.tx;
  lever[1] = q.y - pose.ty;
  lever[2] = q.z - pose.tz;
  esoc_cross_shared(lever, j, j + 3);
  /* A row of the upper triangle per iteration, its terms from `first`
   * (esoc_reg_h_index(a, a), kept as a running sum: no multiplier). */
  esoc_i32 first = 0;
  ESOC_ONE_AT_A_TIME
  for (esoc_i32 a = 0; a < 6; ++a) {
    float wa = w * j[a];
    ESOC_UNROLLED
    for (esoc_i32 b = 0; b < 6; ++b)
      if (b >= a) row[first + b - a] = esoc_round_to_i64(wa * j[b] * ESOC_REG_ONE);
    row[ESOC_REG_G + a] = esoc_round_to_i64(wa * r * ESOC_REG_ONE);
    first += 6 - a;
  }
  row[ESOC_REG_E] = esoc_round_to_i64(w * r * r * ESOC_REG_ONE);
  row[ESOC_REG_N] = 1;
}

#endif /* ESOC_REGISTER_H */
