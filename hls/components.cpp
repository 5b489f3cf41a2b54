#include "components.hpp"


component hls_avalon_slave_component void esoc_scope_limit(EsocRawMaster& raw, hls_avalon_slave_register_argument std::uint32_t n,
                                                      hls_avalon_slave_register_argument float max_range_sq,
                                                      ihc::stream_out<esoc_p3f>& kept, EsocCounterMaster& counters) {
  std::uint32_t nonfinite = 0, out_of_range = 0, in_scope = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const int c = esoc_scope_class(raw[3 * i], raw[3 * i + 1], raw[3 * i + 2], max_range_sq);
    nonfinite += c == ESOC_SCOPE_NONFINITE;
    out_of_range += c == ESOC_SCOPE_OUT_OF_RANGE;
    in_scope += c == ESOC_SCOPE_KEEP;
  }
  const std::uint32_t stride = esoc_decimation_stride(in_scope, ESOC_INPUT_CAP);
  std::uint32_t seen = 0, out = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const esoc_p3f p{raw[3 * i], raw[3 * i + 1], raw[3 * i + 2]};
    if (esoc_scope_class(p.x, p.y, p.z, max_range_sq) != ESOC_SCOPE_KEEP) continue;
    if (seen % stride == 0) {
      kept.write(p);
      ++out;
    }
    ++seen;
  }
  ESOC_STORE_SCOPE_COUNTERS(counters, n, nonfinite, out_of_range, in_scope, out);
}

component hls_avalon_slave_component void esoc_quadrant_scatter(
    ihc::stream_in<esoc_p3f>& kept, hls_avalon_slave_register_argument std::uint32_t n,
    hls_avalon_slave_register_argument float scale, hls_avalon_slave_register_argument std::int32_t floor_fixed,
    ihc::stream_out<esoc_p3i>& q1, ihc::stream_out<esoc_p3i>& q2, ihc::stream_out<esoc_p3i>& q3,
    ihc::stream_out<esoc_p3i>& q4, EsocCounterMaster& counters) {
  esoc_scatter s{};
  for (std::uint32_t i = 0; i < n; ++i) {
    esoc_p3i p;
    switch (esoc_scatter_point(kept.read(), scale, floor_fixed, ESOC_QUAD_CAP, &s, &p)) {
      case 0: q1.write(p); break;  // the quadrant_selector's one-hot flags q1..q4
      case 1: q2.write(p); break;
      case 2: q3.write(p); break;
      case 3: q4.write(p); break;
      default: break;  // below the floor, or its quadrant full
    }
  }
  counters[ESOC_C_FLOOR] = s.floor_cut;
  for (int q = 0; q < 4; ++q) {
    counters[ESOC_C_QUAD_COUNT + q] = s.count[q];
    counters[ESOC_C_QUAD_DROP + q] = s.dropped[q];
  }
}

component hls_avalon_slave_component void esoc_voxel_filter(ihc::stream_in<esoc_p3i>& points,
                                                       hls_avalon_slave_register_argument std::uint32_t n,
                                                       hls_avalon_slave_register_argument std::uint32_t q,
                                                       hls_avalon_slave_register_argument std::int32_t radius,
                                                       ihc::stream_out<esoc_p3i>& voxels, EsocCounterMaster& counters) {
  // mem_quadrant_i and the consumed flags, on chip.
  esoc_p3i pts[ESOC_QUAD_CAP];
  bool consumed[ESOC_QUAD_CAP];
  for (std::uint32_t i = 0; i < n; ++i) {
    pts[i] = points.read();
    consumed[i] = false;
  }
  std::uint32_t emitted = 0, dropped = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    if (consumed[a]) continue;
    if (emitted == ESOC_VOXEL_CAP) {
      ++dropped;
      continue;
    }
    consumed[a] = true;
    const esoc_p3i anchor = pts[a];
    esoc_i64 sx = anchor.x, sy = anchor.y, sz = anchor.z, count = 1;
    for (std::uint32_t b = a + 1; b < n; ++b) {
      if (consumed[b] || !esoc_is_neighbour(anchor, pts[b], radius)) continue;
      sx += pts[b].x;
      sy += pts[b].y;
      sz += pts[b].z;
      ++count;
      consumed[b] = true;
    }
    voxels.write(esoc_centroid(sx, sy, sz, count));
    ++emitted;
  }
  counters[ESOC_C_VOXEL_COUNT + q] = emitted;
  counters[ESOC_C_VOXEL_DROP + q] = dropped;
}

component hls_avalon_slave_component void esoc_map_handler(
    hls_avalon_slave_register_argument std::uint32_t command, ihc::stream_in<esoc_p3i>& voxels,
    hls_avalon_slave_register_argument std::uint32_t count, hls_avalon_slave_register_argument float inv_scale,
    hls_avalon_slave_register_argument float tolerance, hls_avalon_slave_register_argument esoc_motion motion,
    hls_avalon_slave_register_argument esoc_rigid rigid, ihc::stream_in<esoc_p3f>& map_in,
    ihc::stream_out<esoc_p3f>& map_out, EsocCounterMaster& counters) {
  // map_memory: persistent on-chip storage across invocations.
  static esoc_p3f map[ESOC_MAP_CAP];
  static std::uint32_t size = 0;
  if (command == kEsocMapTransform || command == kEsocMapTransformRigid) {
    for (std::uint32_t i = 0; i < size; ++i)
      map[i] = command == kEsocMapTransform ? esoc_transform(map[i], motion) : esoc_transform_rigid(map[i], rigid);
    return;
  }
  if (command == kEsocMapRead) {
    for (std::uint32_t i = 0; i < size; ++i) map_out.write(map[i]);
    return;
  }
  if (command == kEsocMapLoad) {
    for (size = 0; size < count && size < ESOC_MAP_CAP; ++size) map[size] = map_in.read();
    counters[ESOC_C_MAP_SIZE] = size;
    return;
  }
  if (command == kEsocMapInit) size = 0;
  std::uint32_t matched = 0, appended = 0, dropped = 0;
  for (std::uint32_t v = 0; v < count; ++v) {
    const esoc_p3f m = esoc_to_metres(voxels.read(), inv_scale);
    std::uint32_t found = size;
    if (command == kEsocMapUpdate)
      for (std::uint32_t i = 0; i < size && found == size; ++i)
        if (esoc_matches(map[i], m, tolerance)) found = i;
    if (found < size) {
      map[found] = m;
      ++matched;
    } else if (size < ESOC_MAP_CAP) {
      map[size++] = m;
      ++appended;
    } else {
      ++dropped;
    }
  }
  counters[ESOC_C_MAP_SIZE] = size;
  counters[ESOC_C_MAP_MATCHED] = matched;
  counters[ESOC_C_MAP_APPENDED] = appended;
  counters[ESOC_C_MAP_DROP] = dropped;
}

