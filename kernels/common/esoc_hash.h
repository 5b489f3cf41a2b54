/* The hash engine's per-point functions (beyond the paper; --engine hash):
 * integer voxel keys in the world frame, their hash, and the probe rule of
 * the open-addressing tables. Shared by the kernels and the CPU reference,
 * so that both build identical tables. */
#ifndef ESOC_HASH_H
#define ESOC_HASH_H

#include "esoc_point.h"

/* Keys: 21 bits per axis, cells in [-2^20, 2^20), packed x | y | z into 63
 * bits. All ones marks an empty slot and is no key. */
#define ESOC_KEY_HALF 1048576
#define ESOC_EMPTY_KEY (~ESOC_U64(0))
/* World coordinates are accepted within +-100 km of the origin (float, before
 * the conversion to integer mm), so that the conversion cannot overflow. */
#define ESOC_WORLD_LIMIT_M 100000.0f

/* The scan's voxels: a small open-addressing table from key to voxel number
 * (16-byte slots, cache-resident for a scan), and the voxels' accumulators in
 * first-seen order (64-bit fixed-point sums, count, and their slot). A scan
 * slot belongs to the scan whose number it holds; a slot of any other scan
 * is free, so the table is never cleared (the host numbers the scans from 1,
 * and frees every slot when the number starts over, ESOC_LAST_SCAN_NUMBER).
 * The map table holds one voxel's point per slot, and the plane through its
 * neighbourhood that registration aligns scans to (esoc_register.h): the
 * normal in units of 1/32767, the scan that last fitted it, and where the
 * plane lies from the voxel's point. Same layout in OpenCL C and C++
 * (8-byte alignment: 16, 32 and 32 bytes). */
typedef struct {
  esoc_u64 key;
  esoc_u32 voxel, scan;
} esoc_scan_slot;

typedef struct {
  esoc_i64 sx, sy, sz;
  esoc_u32 count, slot;
} esoc_voxel_sum;

typedef struct {
  esoc_u64 key;
  float x, y, z;
  esoc_i16 nx, ny, nz; /* all 0: no plane (too few neighbours, or not flat) */
  esoc_u16 fitted_in;  /* the scan number that fitted it; 0: never */
  float offset;        /* the plane's distance from the voxel's point along the normal, m */
} esoc_map_slot;

/* The scan numbers start over after this one (at 1), so that a map slot's
 * 16-bit mark holds them: the host then frees the scan table and clears the
 * marks (once every 65535 scans, 1.8 hours at 10 Hz). */
#define ESOC_LAST_SCAN_NUMBER 65535u

ESOC_FN int esoc_has_plane(ESOC_GLOBAL const esoc_map_slot *s) { return (s->nx | s->ny | s->nz) != 0; }

ESOC_FN int esoc_in_world(esoc_p3f p) {
  return (int)(esoc_fabsf(p.x) < ESOC_WORLD_LIMIT_M) & (int)(esoc_fabsf(p.y) < ESOC_WORLD_LIMIT_M) &
         (int)(esoc_fabsf(p.z) < ESOC_WORLD_LIMIT_M);
}

/* floor(x) as an integer, for |x| < 2^31: truncation (the C and OpenCL
 * float-to-int conversion) corrected below zero. No libm call, no division. */
ESOC_FN esoc_i32 esoc_floor_to_int(float x) {
  esoc_i32 t = (esoc_i32)x;
  return (float)t > x ? t - 1 : t;
}

/* The key of the cell holding the world point `w` (within the world limit):
 * cell = floor(coordinate * inv_leaf) per axis, in float; ESOC_EMPTY_KEY when
 * a cell index is outside [-2^20, 2^20), that is when an offset cell is not
 * below 2^21 (one unsigned test for the three axes). */
ESOC_FN esoc_u64 esoc_voxel_key(esoc_p3f w, float inv_leaf) {
  esoc_u32 cx = (esoc_u32)(esoc_floor_to_int(w.x * inv_leaf) + ESOC_KEY_HALF),
           cy = (esoc_u32)(esoc_floor_to_int(w.y * inv_leaf) + ESOC_KEY_HALF),
           cz = (esoc_u32)(esoc_floor_to_int(w.z * inv_leaf) + ESOC_KEY_HALF);
  esoc_u64 key = ((esoc_u64)cx << 42) | ((esoc_u64)cy << 21) | (esoc_u64)cz;
  return (cx | cy | cz) < 2u * ESOC_KEY_HALF ? key : ESOC_EMPTY_KEY;
}

/* v rotated left by r, 0 < r < 32. */
ESOC_FN esoc_u32 esoc_rotl32(esoc_u32 v, esoc_u32 r) { return (v << r) | (v >> (32u - r)); }

/* The key's slot hash: the three 21-bit cells mixed by the first four rounds
 * of Bob Jenkins' lookup3 final(), xor, subtract and rotate only, so that a
 * probe site takes no DSP block on the FPGA (a 64-bit multiplicative mix
 * takes 12). Every key bit reaches every slot bit; on esoc-lam's maps its
 * probe counts are those of a random hash (docs/de1soc.md). */
ESOC_FN esoc_u32 esoc_key_hash(esoc_u64 key) {
  esoc_u32 field = 2u * ESOC_KEY_HALF - 1u;
  esoc_u32 a = (esoc_u32)(key >> 42), b = (esoc_u32)(key >> 21) & field, c = (esoc_u32)key & field;
  c ^= b;
  c -= esoc_rotl32(b, 14u);
  a ^= c;
  a -= esoc_rotl32(c, 11u);
  b ^= a;
  b -= esoc_rotl32(a, 25u);
  c ^= b;
  c -= esoc_rotl32(b, 16u);
  return c;
}

/* What becomes of one raw point in the hash engine, decided on its own (so
 * that a device may decide all points at once): scope class, floor cut, world
 * frame, key, and its fixed-point world coordinates. */
#define ESOC_POINT_VOXEL 0        /* in scope, above the floor, on the grid */
#define ESOC_POINT_NONFINITE 1
#define ESOC_POINT_OUT_OF_RANGE 2
#define ESOC_POINT_FLOOR 3        /* in scope, below the floor cut */
#define ESOC_POINT_OFF_GRID 4     /* in scope, beyond the world limit or the key range */

typedef struct {
  esoc_u64 key;
  esoc_i32 x, y, z;
  esoc_u32 status;
} esoc_hash_point;

/* In scope (counted by the limiter's decimation) unless non-finite or far. */
ESOC_FN int esoc_in_scope_status(esoc_u32 status) {
  return status != ESOC_POINT_NONFINITE && status != ESOC_POINT_OUT_OF_RANGE;
}

/* The outcome from the checks in order: scope class `c`, floor cut, grid
 * (`on_grid`: in the world limit and the key range; read only when the
 * earlier checks passed). The first failed check names it, as successive
 * selects, not a chain of branches. */
ESOC_FN esoc_u32 esoc_hash_status(int c, int above, int on_grid) {
  esoc_u32 status = on_grid ? ESOC_POINT_VOXEL : ESOC_POINT_OFF_GRID;
  status = above ? status : ESOC_POINT_FLOOR;
  status = c == ESOC_SCOPE_OUT_OF_RANGE ? ESOC_POINT_OUT_OF_RANGE : status;
  return c == ESOC_SCOPE_NONFINITE ? ESOC_POINT_NONFINITE : status;
}

/* The floor cut on the lidar-frame z; z is replaced by zero unless in scope,
 * so that its conversion is always in range. */
ESOC_FN int esoc_hash_above_floor(esoc_p3f p, int c, float scale, esoc_i32 floor_fixed) {
  return esoc_to_fixed_axis(c == ESOC_SCOPE_KEEP ? p.z : 0.0f, scale) >= floor_fixed;
}

/* The outcomes the lidar frame decides alone: non-finite, out of range,
 * below the floor; ESOC_POINT_VOXEL when the world frame has to decide. */
ESOC_FN esoc_u32 esoc_hash_local_status(esoc_p3f p, float max_range_sq, float scale, esoc_i32 floor_fixed) {
  int c = esoc_scope_class(p.x, p.y, p.z, max_range_sq);
  return esoc_hash_status(c, esoc_hash_above_floor(p, c, scale, floor_fixed), 1);
}

/* Written without early exits: every point takes the same path and the
 * outcome is selected at the end, so that a CPU decides points without
 * mispredicted branches and a compiler vectorises the loop over them.
 * Coordinates that failed a check are replaced by zero before each
 * float-to-int conversion, which is then always within range. */
ESOC_FN esoc_hash_point esoc_hash_classify(esoc_p3f p, float max_range_sq, esoc_rigid pose, float scale,
                                           esoc_i32 floor_fixed, float inv_leaf) {
  int c = esoc_scope_class(p.x, p.y, p.z, max_range_sq);
  int above = esoc_hash_above_floor(p, c, scale, floor_fixed);
  esoc_p3f w = esoc_transform_rigid(p, pose);
  int in_world = esoc_in_world(w);
  w.x = in_world ? w.x : 0.0f;
  w.y = in_world ? w.y : 0.0f;
  w.z = in_world ? w.z : 0.0f;
  esoc_u64 key = esoc_voxel_key(w, inv_leaf);
  int voxel = (c == ESOC_SCOPE_KEEP) & above & in_world & (key != ESOC_EMPTY_KEY);
  esoc_p3i v = esoc_to_fixed(w, scale);
  esoc_hash_point h;
  h.key = voxel ? key : ESOC_EMPTY_KEY;
  h.x = voxel ? v.x : 0;
  h.y = voxel ? v.y : 0;
  h.z = voxel ? v.z : 0;
  h.status = esoc_hash_status(c, above, voxel); /* voxel: on the grid, as far as it matters */
  return h;
}

/* The scan table's mask for a scan of n raw points, of which at most
 * `input_capacity` are kept: the first power of two above the kept points in
 * slots of the (larger) table: k points make at most k voxels, so a slot
 * stays free and every probe ends, and a scan probes only a small,
 * cache-resident part of the table. `max_mask` is the table's own. */
ESOC_FN esoc_u32 esoc_scan_mask(esoc_u32 n, esoc_u32 input_capacity, esoc_u32 max_mask) {
  esoc_u32 kept = n < input_capacity ? n : input_capacity;
  esoc_u32 slots = 2u;
  while (slots <= kept && slots - 1u < max_mask) slots <<= 1;
  return slots - 1u;
}

/* Linear probing over a power-of-two table. */
ESOC_FN esoc_u32 esoc_first_slot(esoc_u64 key, esoc_u32 mask) { return esoc_key_hash(key) & mask; }
ESOC_FN esoc_u32 esoc_next_slot(esoc_u32 slot, esoc_u32 mask) { return (slot + 1u) & mask; }

/* The key of the cell at offset (dx, dy, dz), each in {-1, 0, 1}, from the
 * cell `key`; ESOC_EMPTY_KEY when it would leave the key range (a packed
 * addition would carry into the next axis instead). */
ESOC_FN esoc_u64 esoc_offset_key(esoc_u64 key, esoc_i32 dx, esoc_i32 dy, esoc_i32 dz) {
  esoc_u32 field = 2u * ESOC_KEY_HALF - 1u;
  esoc_u32 cx = (esoc_u32)(key >> 42) + (esoc_u32)dx, cy = ((esoc_u32)(key >> 21) & field) + (esoc_u32)dy,
           cz = ((esoc_u32)key & field) + (esoc_u32)dz;
  esoc_u64 moved = ((esoc_u64)cx << 42) | ((esoc_u64)cy << 21) | (esoc_u64)cz;
  return (cx | cy | cz) < 2u * ESOC_KEY_HALF ? moved : ESOC_EMPTY_KEY;
}

/* The slot of `key` in scan `scan`'s table, or the free slot where it goes. */
ESOC_FN esoc_u32 esoc_scan_find(ESOC_GLOBAL const esoc_scan_slot *table, esoc_u64 key, esoc_u32 mask, esoc_u32 scan) {
  esoc_u32 slot = esoc_first_slot(key, mask);
  while (table[slot].scan == scan && table[slot].key != key) slot = esoc_next_slot(slot, mask);
  return slot;
}

/* The slot of `key` in the map table, or the free slot where it goes. */
ESOC_FN esoc_u32 esoc_map_find(ESOC_GLOBAL const esoc_map_slot *map, esoc_u64 key, esoc_u32 mask) {
  esoc_u32 slot = esoc_first_slot(key, mask);
  while (map[slot].key != ESOC_EMPTY_KEY && map[slot].key != key) slot = esoc_next_slot(slot, mask);
  return slot;
}

/* Whether one of the 26 cells around `key` holds a voxel of scan `scan` with
 * at least `min_points` points: then a sparser voxel at `key` is taken for
 * range outliers of that surface (docs/hash-engine.md, step 7). `table`
 * and `sums` are the scan's, `mask` its scan table mask. */
ESOC_FN int esoc_dense_neighbour(ESOC_GLOBAL const esoc_scan_slot *table, ESOC_GLOBAL const esoc_voxel_sum *sums,
                                 esoc_u64 key, esoc_u32 mask, esoc_u32 scan, esoc_u32 min_points) {
  for (esoc_i32 d = 0; d < 27; ++d) {
    esoc_u64 other = esoc_offset_key(key, d / 9 - 1, d / 3 % 3 - 1, d % 3 - 1);
    if (d == 13 || other == ESOC_EMPTY_KEY) continue; /* the cell itself; outside the key range */
    esoc_u32 slot = esoc_scan_find(table, other, mask, scan);
    if (table[slot].scan == scan && sums[table[slot].voxel].count >= min_points) return 1;
  }
  return 0;
}

#endif /* ESOC_HASH_H */
