#include "core/reference_stages.hpp"

#include <algorithm>
#include <vector>

namespace esoc::reference {
namespace {

esoc_p3f load(const std::vector<float>& b, std::size_t i) { return {b[3 * i], b[3 * i + 1], b[3 * i + 2]}; }
esoc_p3i load(const std::vector<std::int32_t>& b, std::size_t i) { return {b[3 * i], b[3 * i + 1], b[3 * i + 2]}; }

void store(std::vector<float>& b, std::size_t i, esoc_p3f p) {
  b[3 * i] = p.x;
  b[3 * i + 1] = p.y;
  b[3 * i + 2] = p.z;
}

void store(std::vector<std::int32_t>& b, std::size_t i, esoc_p3i p) {
  b[3 * i] = p.x;
  b[3 * i + 1] = p.y;
  b[3 * i + 2] = p.z;
}

// Decimation needs the count in scope first; a scan that fits needs none.
std::uint32_t scope_stride(const Params& p, const float* raw, std::uint32_t n) {
  return esoc_scope_stride(raw, n, p.scan.max_range_sq(), p.scan.input_capacity);
}

// The hash engine's counts over a scan's decided points, and the listing of
// the kept voxel points of a chunk, both without data-dependent branches: a
// point's outcome is random in a scan's firing order, so a branch on it would
// mispredict.
struct Tally {
  std::uint32_t nonfinite = 0, out_of_range = 0, in_scope = 0, kept = 0, floor_cut = 0, off_grid = 0;
};

// Every point in scope kept (no decimation: the hash engine's default, whose
// input capacity is the raw capacity): the counts are sums the compiler
// vectorises, and the listing one add per point. Returns the listed points.
std::uint32_t tally_chunk(const DecidedChunk& d, std::uint32_t m, Tally& t, std::uint32_t* listed) {
  std::uint32_t nonfinite = 0, out_of_range = 0, floor_cut = 0, off_grid = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    nonfinite += d.status[i] == ESOC_POINT_NONFINITE;
    out_of_range += d.status[i] == ESOC_POINT_OUT_OF_RANGE;
    floor_cut += d.status[i] == ESOC_POINT_FLOOR;
    off_grid += d.status[i] == ESOC_POINT_OFF_GRID;
  }
  std::uint32_t packed = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    listed[packed] = i;
    packed += d.status[i] == ESOC_POINT_VOXEL;
  }
  const std::uint32_t scoped = m - nonfinite - out_of_range;
  t.nonfinite += nonfinite;
  t.out_of_range += out_of_range;
  t.in_scope += scoped;
  t.kept += scoped;
  t.floor_cut += floor_cut;
  t.off_grid += off_grid;
  return packed;
}

// The same with decimation: every stride-th point in scope is kept, `phase`
// (points in scope so far, modulo the stride) carried from chunk to chunk.
std::uint32_t tally_decimated_chunk(const DecidedChunk& d, std::uint32_t m, std::uint32_t stride, std::uint32_t& phase,
                                    Tally& t, std::uint32_t* listed) {
  std::uint32_t packed = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    const esoc_u32 status = d.status[i];
    const std::uint32_t scoped = esoc_in_scope_status(status), taken = scoped & (phase == 0);
    t.nonfinite += status == ESOC_POINT_NONFINITE;
    t.out_of_range += status == ESOC_POINT_OUT_OF_RANGE;
    t.in_scope += scoped;
    phase = scoped ? (phase + 1 == stride ? 0 : phase + 1) : phase;
    t.kept += taken;
    t.floor_cut += taken & (status == ESOC_POINT_FLOOR);
    t.off_grid += taken & (status == ESOC_POINT_OFF_GRID);
    listed[packed] = i;
    packed += taken & (status == ESOC_POINT_VOXEL);
  }
  return packed;
}

}  // namespace

void scope_limit(const Params& p, const float* raw, std::uint32_t n, StageBuffers& b) {
  const float r2 = p.scan.max_range_sq();
  const std::uint32_t stride = scope_stride(p, raw, n);
  std::uint32_t nonfinite = 0, out_of_range = 0, in_scope = 0, kept = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const float* q = raw + 3 * std::size_t{i};
    const int cls = esoc_scope_class(q[0], q[1], q[2], r2);
    nonfinite += cls == ESOC_SCOPE_NONFINITE;
    out_of_range += cls == ESOC_SCOPE_OUT_OF_RANGE;
    if (cls != ESOC_SCOPE_KEEP) continue;
    if (in_scope++ % stride == 0) store(b.kept, kept++, {q[0], q[1], q[2]});
  }
  ESOC_STORE_SCOPE_COUNTERS(b.counters, n, nonfinite, out_of_range, in_scope, kept);
}

void quadrant_scatter(const Params& p, StageBuffers& b) {
  Counters& c = b.counters;
  esoc_scatter s{};
  const float scale = p.scan.scale_f();
  const esoc_i32 floor_fixed = p.scan.floor_fixed();
  for (std::uint32_t i = 0; i < c[ESOC_C_KEPT]; ++i) {
    esoc_p3i v;
    const int q = esoc_scatter_point(load(b.kept, i), scale, floor_fixed, p.paper.quadrant_capacity, &s, &v);
    if (q >= 0) store(b.quadrants, std::size_t{p.paper.quadrant_capacity} * q + s.count[q] - 1, v);
  }
  c[ESOC_C_FLOOR] = s.floor_cut;
  for (int q = 0; q < 4; ++q) {
    c[ESOC_C_QUAD_COUNT + q] = s.count[q];
    c[ESOC_C_QUAD_DROP + q] = s.dropped[q];
  }
}

void voxel_filter(const Params& p, int q, StageBuffers& b, std::uint64_t* inner_trips) {
  const std::uint32_t n = b.counters[ESOC_C_QUAD_COUNT + q];
  const std::size_t in = std::size_t{p.paper.quadrant_capacity} * q, out = std::size_t{p.paper.voxel_capacity} * q;
  const esoc_i32 radius = p.paper.neighbour_fixed(p.scan);
  std::vector<bool> consumed(n, false);
  std::uint32_t emitted = 0, dropped = 0;
  std::uint64_t trips = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    if (consumed[a]) continue;
    if (emitted == p.paper.voxel_capacity) {
      ++dropped;
      continue;
    }
    consumed[a] = true;
    trips += n - a - 1;
    const esoc_p3i anchor = load(b.quadrants, in + a);
    esoc_i64 sx = anchor.x, sy = anchor.y, sz = anchor.z, count = 1;
    for (std::uint32_t k = a + 1; k < n; ++k) {
      if (consumed[k]) continue;
      const esoc_p3i v = load(b.quadrants, in + k);
      if (!esoc_is_neighbour(anchor, v, radius)) continue;
      sx += v.x;
      sy += v.y;
      sz += v.z;
      ++count;
      consumed[k] = true;
    }
    store(b.voxels, out + emitted++, esoc_centroid(sx, sy, sz, count));
  }
  b.counters[ESOC_C_VOXEL_COUNT + q] = emitted;
  b.counters[ESOC_C_VOXEL_DROP + q] = dropped;
  if (inner_trips) *inner_trips = trips;
}

void map_init(const Params& p, StageBuffers& b) {
  Counters& c = b.counters;
  std::uint32_t size = 0, dropped = 0;
  const float inv_scale = p.scan.inv_scale();
  for (int q = 0; q < 4; ++q) {
    for (std::uint32_t v = 0; v < c[ESOC_C_VOXEL_COUNT + q]; ++v) {
      if (size == p.scan.map_capacity) {
        ++dropped;
        continue;
      }
      const esoc_p3i voxel = load(b.voxels, std::size_t{p.paper.voxel_capacity} * q + v);
      store(b.map, size++, esoc_to_metres(voxel, inv_scale));
    }
  }
  c[ESOC_C_MAP_SIZE] = size;
  c[ESOC_C_MAP_MATCHED] = 0;
  c[ESOC_C_MAP_APPENDED] = size;
  c[ESOC_C_MAP_DROP] = dropped;
}

void map_transform(const esoc_motion& m, StageBuffers& b) {
  for (std::uint32_t i = 0; i < b.counters[ESOC_C_MAP_SIZE]; ++i) store(b.map, i, esoc_transform(load(b.map, i), m));
}

void map_transform_rigid(const esoc_rigid& m, StageBuffers& b) {
  for (std::uint32_t i = 0; i < b.counters[ESOC_C_MAP_SIZE]; ++i)
    store(b.map, i, esoc_transform_rigid(load(b.map, i), m));
}

void map_update(const Params& p, StageBuffers& b, std::uint64_t* search_trips) {
  Counters& c = b.counters;
  std::uint32_t size = c[ESOC_C_MAP_SIZE], matched = 0, appended = 0, dropped = 0;
  const float tolerance = p.paper.match_tolerance(), inv_scale = p.scan.inv_scale();
  std::uint64_t compared = 0;
  for (int q = 0; q < 4; ++q) {
    for (std::uint32_t v = 0; v < c[ESOC_C_VOXEL_COUNT + q]; ++v) {
      const esoc_p3f m = esoc_to_metres(load(b.voxels, std::size_t{p.paper.voxel_capacity} * q + v), inv_scale);
      std::uint32_t i = 0;
      while (i < size && !esoc_matches(load(b.map, i), m, tolerance)) ++i;
      compared += i < size ? i + 1 : size;
      if (i < size) {
        store(b.map, i, m);
        ++matched;
      } else if (size < p.scan.map_capacity) {
        store(b.map, size++, m);
        ++appended;
      } else {
        ++dropped;
      }
    }
  }
  c[ESOC_C_MAP_SIZE] = size;
  c[ESOC_C_MAP_MATCHED] = matched;
  c[ESOC_C_MAP_APPENDED] = appended;
  c[ESOC_C_MAP_DROP] = dropped;
  if (search_trips) *search_trips = compared;
}

void hash_scan(const Params& p, const float* raw, std::uint32_t n, const esoc_rigid& pose, Counters& c,
               HashTables& t) {
  const std::uint32_t stride = scope_stride(p, raw, n);
  const std::uint32_t mask = esoc_scan_mask(n, p.scan.input_capacity, static_cast<std::uint32_t>(t.scan.size() - 1));
  // The parameters in the per-point form, once per scan, not per chunk.
  const float max_range_sq = p.scan.max_range_sq(), scale = p.scan.scale_f(), inv_leaf = p.hash.inv_leaf();
  const esoc_i32 floor_fixed = p.scan.floor_fixed();
  Tally tally;
  std::uint32_t phase = 0, voxels = 0;  // phase: in_scope % stride
  DecidedChunk d;
  std::uint32_t taken_voxel_points[DecidedChunk::kPoints];
  for (std::uint32_t first = 0; first < n; first += DecidedChunk::kPoints) {
    const std::uint32_t m = std::min(n - first, DecidedChunk::kPoints);
    classify_chunk(raw + 3 * std::size_t{first}, m, max_range_sq, pose, scale, floor_fixed, inv_leaf, d);
    const std::uint32_t packed = stride == 1 ? tally_chunk(d, m, tally, taken_voxel_points)
                                             : tally_decimated_chunk(d, m, stride, phase, tally, taken_voxel_points);
    // The kept voxel points into the scan's voxels, in scan order.
    for (std::uint32_t k = 0; k < packed; ++k) {
      const std::uint32_t i = taken_voxel_points[k];
      const esoc_u64 key = d.key[i];
      const std::uint32_t slot = esoc_scan_find(t.scan.data(), key, mask, t.scan_number);
      if (t.scan[slot].scan != t.scan_number) {
        t.scan[slot] = esoc_scan_slot{key, voxels, t.scan_number};
        t.sums[voxels++] = esoc_voxel_sum{0, 0, 0, 0, slot};
      }
      esoc_voxel_sum& s = t.sums[t.scan[slot].voxel];
      s.sx += d.x[i];
      s.sy += d.y[i];
      s.sz += d.z[i];
      ++s.count;
    }
  }
  ESOC_STORE_SCOPE_COUNTERS(c, n, tally.nonfinite, tally.out_of_range, tally.in_scope, tally.kept);
  c[ESOC_C_FLOOR] = tally.floor_cut;
  c[ESOC_C_KEY_RANGE] = tally.off_grid;
  c[ESOC_C_SCAN_VOXELS] = voxels;
}

void hash_merge(const Params& p, Counters& c, HashTables& t) {
  const std::uint32_t mask = static_cast<std::uint32_t>(t.map.size() - 1);
  const std::uint32_t scan_mask =
      esoc_scan_mask(c[ESOC_C_POINTS_IN], p.scan.input_capacity, static_cast<std::uint32_t>(t.scan.size() - 1));
  const std::uint32_t voxels = c[ESOC_C_SCAN_VOXELS];
  const float inv_scale = p.scan.inv_scale();
  std::uint32_t size = c[ESOC_C_MAP_SIZE], matched = 0, appended = 0, dropped = 0, sparse = 0;
  t.appended.clear();
  for (std::uint32_t v = 0; v < voxels; ++v) {
#if defined(__GNUC__)
    // The map is far larger than the caches: fetch a later voxel's slot early.
    if (v + 8 < voxels) __builtin_prefetch(&t.map[esoc_first_slot(t.scan[t.sums[v + 8].slot].key, mask)], 1);
#endif
    const esoc_voxel_sum& s = t.sums[v];
    const esoc_u64 key = t.scan[s.slot].key;
    esoc_map_slot& slot = t.map[esoc_map_find(t.map.data(), key, mask)];
    if (slot.key == key) {  // the first view stays
      ++matched;
      continue;
    }
    if (s.count < p.hash.min_points &&
        esoc_dense_neighbour(t.scan.data(), t.sums.data(), key, scan_mask, t.scan_number, p.hash.min_points)) {
      sparse += s.count;
      continue;
    }
    if (size == p.scan.map_capacity) {
      ++dropped;
      continue;
    }
    const esoc_p3f m = esoc_to_metres(esoc_centroid(s.sx, s.sy, s.sz, s.count), inv_scale);
    slot.key = key;
    ++size;
    ++appended;
    t.appended.push_back(static_cast<std::uint32_t>(&slot - t.map.data()));
    slot.x = m.x;
    slot.y = m.y;
    slot.z = m.z;
    slot.nx = slot.ny = slot.nz = 0;
    slot.fitted_in = 0;
    slot.offset = 0.0f;
  }
  t.refits.resize(std::min<std::uint64_t>(27ull * appended, size));  // each map voxel listed once at most
  std::uint32_t listed = 0;
  for (std::uint32_t a = 0; a < appended; ++a)
    listed = esoc_list_refits(t.map.data(), mask, t.appended[a], t.scan_number, t.refits.data(), listed);
  c[ESOC_C_MAP_SIZE] = size;
  c[ESOC_C_MAP_MATCHED] = matched;
  c[ESOC_C_MAP_APPENDED] = appended;
  c[ESOC_C_MAP_DROP] = dropped;
  c[ESOC_C_SPARSE] = sparse;
  c[ESOC_C_REFITS] = listed;
}

void hash_refit(const Counters& c, HashTables& t) {
  const std::uint32_t mask = static_cast<std::uint32_t>(t.map.size() - 1);
  for (std::uint32_t i = 0; i < c[ESOC_C_REFITS]; ++i) esoc_fit_plane(t.map.data(), mask, t.refits[i]);
}

RegistrationSystem registration_system(const Params& p, const std::vector<float>& xyz, const esoc_rigid& pose,
                                       const HashTables& t, float max_dist_sq, float kernel_sq) {
  const std::uint32_t mask = static_cast<std::uint32_t>(t.map.size() - 1);
  const float inv_leaf = p.hash.inv_leaf();
  RegistrationSystem sum{}, row{};
  for (std::size_t i = 0; i < xyz.size() / 3; ++i) {
    esoc_reg_row({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}, pose, t.map.data(), mask, inv_leaf, max_dist_sq,
                 kernel_sq, row.data());
    for (int k = 0; k < ESOC_REG_TERMS; ++k) sum[k] += row[k];
  }
  return sum;
}

}  // namespace esoc::reference
