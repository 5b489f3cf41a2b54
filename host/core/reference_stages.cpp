#include "reference_stages.hpp"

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

}  // namespace

void scope_limit(const Params& p, const float* raw, std::uint32_t n, StageBuffers& b) {
  const float r2 = p.max_range_sq();
  std::vector<std::uint32_t> in_scope;
  Counters& c = b.counters;
  c[ESOC_C_NONFINITE] = c[ESOC_C_OUT_OF_RANGE] = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const int cls = esoc_scope_class(raw[3 * i], raw[3 * i + 1], raw[3 * i + 2], r2);
    if (cls == ESOC_SCOPE_KEEP) in_scope.push_back(i);
    else ++c[cls == ESOC_SCOPE_NONFINITE ? ESOC_C_NONFINITE : ESOC_C_OUT_OF_RANGE];
  }
  const auto total = static_cast<std::uint32_t>(in_scope.size());
  const std::uint32_t stride = esoc_decimation_stride(total, p.input_capacity);
  std::uint32_t kept = 0;
  for (std::uint32_t j = 0; j < total; j += stride, ++kept) {
    const float* q = raw + 3 * std::size_t{in_scope[j]};
    store(b.kept, kept, {q[0], q[1], q[2]});
  }
  c[ESOC_C_POINTS_IN] = n;
  c[ESOC_C_INPUT_CAP] = total - kept;
  c[ESOC_C_KEPT] = kept;
}

void quadrant_scatter(const Params& p, StageBuffers& b) {
  Counters& c = b.counters;
  std::uint32_t count[4] = {0, 0, 0, 0}, dropped[4] = {0, 0, 0, 0}, floor_cut = 0;
  for (std::uint32_t i = 0; i < c[ESOC_C_KEPT]; ++i) {
    const esoc_p3i v = esoc_to_fixed(load(b.kept, i), p.scale_f());
    if (v.z < p.floor_fixed()) {
      ++floor_cut;
      continue;
    }
    const int q = esoc_quadrant(v);
    if (count[q] == p.quadrant_capacity) {
      ++dropped[q];
      continue;
    }
    store(b.quadrants, std::size_t{p.quadrant_capacity} * q + count[q]++, v);
  }
  c[ESOC_C_FLOOR] = floor_cut;
  for (int q = 0; q < 4; ++q) {
    c[ESOC_C_QUAD_COUNT + q] = count[q];
    c[ESOC_C_QUAD_DROP + q] = dropped[q];
  }
}

void voxel_filter(const Params& p, int q, StageBuffers& b, std::uint64_t* inner_trips) {
  const std::uint32_t n = b.counters[ESOC_C_QUAD_COUNT + q];
  const std::size_t in = std::size_t{p.quadrant_capacity} * q, out = std::size_t{p.voxel_capacity} * q;
  const esoc_i32 radius = p.neighbour_fixed();
  std::vector<bool> consumed(n, false);
  std::uint32_t emitted = 0, dropped = 0;
  std::uint64_t trips = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    if (consumed[a]) continue;
    if (emitted == p.voxel_capacity) {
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
  for (int q = 0; q < 4; ++q) {
    for (std::uint32_t v = 0; v < c[ESOC_C_VOXEL_COUNT + q]; ++v) {
      if (size == p.map_capacity) {
        ++dropped;
        continue;
      }
      const esoc_p3i voxel = load(b.voxels, std::size_t{p.voxel_capacity} * q + v);
      store(b.map, size++, esoc_to_metres(voxel, p.inv_scale()));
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
  const float tolerance = p.match_tolerance();
  std::uint64_t compared = 0;
  for (int q = 0; q < 4; ++q) {
    for (std::uint32_t v = 0; v < c[ESOC_C_VOXEL_COUNT + q]; ++v) {
      const esoc_p3f m = esoc_to_metres(load(b.voxels, std::size_t{p.voxel_capacity} * q + v), p.inv_scale());
      std::uint32_t i = 0;
      while (i < size && !esoc_matches(load(b.map, i), m, tolerance)) ++i;
      compared += i < size ? i + 1 : size;
      if (i < size) {
        store(b.map, i, m);
        ++matched;
      } else if (size < p.map_capacity) {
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

}  // namespace esoc::reference
