// A cycle model of the kernel pipeline on the FPGA: trip counts per loop from
// the loop structure of kernels/*.cl (and, for the two data-dependent inner
// loops, from the reference run), an initiation interval per loop, and a fill
// latency per loop. An estimate until a board run measures it.
#pragma once

#include "gate.hpp"
#include "reference_backend.hpp"

namespace esoc::fpga {

struct CycleAssumptions {
  int ii = 1;                 // initiation interval of every pipelined loop
  long ddr_fill = 100;        // cycles to fill a loop reading DDR (memory latency)
  long onchip_fill = 10;      // cycles to fill a loop over on-chip memory
  int voxel_units = 1;        // voxel filter pipelines (1: the quadrants run in turn)
  bool overlap_transform = true;  // the map transform runs beside the scan stages
};

struct StageCycles {
  double scope = 0, scatter = 0, voxel = 0, init = 0, transform = 0, update = 0;
  double total = 0;  // the critical path of the scan
};

// Cycles for one processed scan, from its counters and inner-loop trips;
// `map_before` is the map size when the scan started.
StageCycles scan_cycles(Outcome outcome, const Counters& c, const InnerTrips& trips, std::uint32_t map_before,
                        const CycleAssumptions& a);

}  // namespace esoc::fpga
