#include "cycles.hpp"

#include <algorithm>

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

}  // namespace esoc::fpga
