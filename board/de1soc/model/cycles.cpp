#include "cycles.hpp"

#include <algorithm>

#include "common/esoc_hash.h"
#include "common/esoc_register.h"

namespace esoc::fpga {

StageCycles scan_cycles(Outcome outcome, const Counters& c, const InnerTrips& trips, std::uint32_t map_before,
                        const CycleAssumptions& a) {
  StageCycles s;
  const double ii = a.ii, ddr = static_cast<double>(a.ddr_fill), chip = static_cast<double>(a.onchip_fill);
  if (outcome != Outcome::Init) s.transform = ii * map_before + ddr;  // one pass over the map
  if (outcome == Outcome::Init || outcome == Outcome::Integrated) {
    // scope_limit: two passes over the raw scan.
    s.scope = 2 * (ii * c[ESOC_C_POINTS_IN] + ddr);
    s.scatter = ii * c[ESOC_C_KEPT] + ddr;
    // voxel_filter per quadrant: copy in, clear the flags, the anchor loop,
    // and per anchor (emitted voxel) one inner loop over the later points.
    double quadrants[4];
    for (int q = 0; q < 4; ++q) {
      const double n = c[ESOC_C_QUAD_COUNT + q], anchors = c[ESOC_C_VOXEL_COUNT + q];
      quadrants[q] = ii * (3 * n) + ddr + ii * n + chip + ii * n + chip +
                     ii * static_cast<double>(trips.voxel[q]) + anchors * chip;
    }
    std::sort(quadrants, quadrants + 4);
    for (int q = 0; q < 4; ++q)  // the quadrants share the pipelines round-robin
      if ((3 - q) % a.voxel_units == 0) s.voxel += quadrants[q];
    double voxels = 0;
    for (int q = 0; q < 4; ++q) voxels += c[ESOC_C_VOXEL_COUNT + q];
    if (outcome == Outcome::Init) {
      s.init = ii * voxels + ddr;
    } else {
      // map_update: copy the map in, per voxel one search, write it back.
      s.update = ii * 3 * map_before + ddr + ii * static_cast<double>(trips.map_update) + voxels * chip +
                 ii * 3 * c[ESOC_C_MAP_SIZE] + ddr;
    }
  }
  const double scan = s.scope + s.scatter + s.voxel;
  const double before_map = a.overlap_transform ? std::max(scan, s.transform) : scan + s.transform;
  s.total = before_map + s.init + s.update;
  return s;
}

double probes_hit(double alpha) { return 0.5 * (1 + 1 / (1 - alpha)); }
double probes_miss(double alpha) { return 0.5 * (1 + 1 / ((1 - alpha) * (1 - alpha))); }

HashStageCycles hash_scan_cycles(const HashWork& w, const HashAssumptions& a) {
  HashStageCycles s;
  const Counters& c = w.counters;
  const double ii = a.ii, fill = static_cast<double>(a.ddr_fill), lat = static_cast<double>(a.random_latency);
  const double map_load = static_cast<double>(w.map_before) / w.map_slots;
  // Registration runs on every scan it is on, before the gate's decision.
  if (w.iterations > 0) {
    const double n = w.registration_points;
    // register_rows, data-parallel: each point's up to 8 candidate cells
    // (its own, then the 2x2x2 near its corner), independent reads the
    // pipeline overlaps, so the memory's random rate bounds it, unless the
    // row's loop of 6 (a row of J^T W J an iteration) is slower.
    const double per_point = std::max(8 * probes_hit(map_load) * a.random_interval, 6 * ii);
    s.rows = w.iterations * (n * per_point + lat);
    // register_sum: the rows stream in (29 64-bit terms each).
    s.sum = w.iterations * (std::max(ii * n, n * ESOC_REG_TERMS * 8 / a.stream_bytes_per_cycle) + fill);
  }
  if (w.outcome == Outcome::Init || w.outcome == Outcome::Integrated) {
    const double n = c[ESOC_C_POINTS_IN];
    // hash_points, data-parallel: a raw point in (3 floats), its record
    // out, both streamed (consecutive work-items, consecutive addresses).
    const double bytes = 3 * sizeof(float) + sizeof(esoc_hash_point);
    s.points = std::max(ii * n, n * bytes / a.stream_bytes_per_cycle) + fill;
    // hash_scan, one loop over the points: a voxel point's probe, then the
    // read-modify-write of its voxel's sums, two dependent DDR reads that
    // also depend on the previous point's writes (the same voxel may
    // follow), so each point waits for both.
    const double voxel_points = c[ESOC_C_KEPT] - c[ESOC_C_FLOOR] - c[ESOC_C_KEY_RANGE];
    const double voxels = c[ESOC_C_SCAN_VOXELS];
    s.scan = ii * n + fill + voxel_points * probes_hit(voxels / w.scan_slots) * lat * 2;
    // hash_merge: per scan voxel a dependent probe of the map table, and the
    // new voxel's slot written (the sparse-neighbour test is not counted);
    // then the list of planes to fit, a loop over the appended voxels' 27
    // cells, each probe waiting for the one before, whose mark it may read.
    s.merge = voxels * probes_miss(map_load) * lat + 27.0 * c[ESOC_C_MAP_APPENDED] * probes_hit(map_load) * lat + fill;
    // hash_refit, data-parallel, a fit a work-item: aoc keeps many
    // work-items in flight through an NDRange kernel's loops, so their
    // reads (27 neighbours, then 2 along the normal) overlap and the
    // memory's random rate bounds a fit, unless its longest loop, the 27
    // neighbours an iteration a cycle, is slower; the power method's
    // dependent steps are hidden the same way.
    s.refit = c[ESOC_C_REFITS] * std::max(29 * probes_hit(map_load) * a.random_interval, 27.0 * ii) + lat + fill;
  }
  s.total = s.points + s.scan + s.merge + s.refit + s.rows + s.sum;
  return s;
}

}  // namespace esoc::fpga
