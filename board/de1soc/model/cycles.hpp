// A cycle model of the kernel pipeline on the FPGA: trip counts per loop from
// the loop structure of kernels/*.cl (and, for the two data-dependent inner
// loops, from the reference run), an initiation interval per loop, and a fill
// latency per loop. The hash engine's kernels (kernels/hash/) keep their
// tables in DDR and are modelled by their random accesses. An estimate until
// a board run measures it.
#pragma once

#include "core/gate.hpp"
#include "core/reference_backend.hpp"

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

// The hash engine and registration. Its tables (the scan table, the voxel
// sums, the map table of 32-byte slots) are far larger than the Cyclone V's
// 4 Mbit of M10K, so they live in the HPS DDR3 (400 MHz, 32 bits: 3.2 GB/s
// peak), reached through the BSP's 256-bit FPGA-to-SDRAM port.
struct HashAssumptions {
  int ii = 1;
  long ddr_fill = 100;
  // Assumed, to be measured on the board: a random read of a table slot
  // takes 40 kernel cycles from issue to data (400 ns at 100 MHz: the SDRAM
  // controller's arbitration, a DDR3 row miss, the clock crossing), and the
  // memory sustains one independent random access every 2 cycles (50 M/s,
  // an eighth of the 32-byte bursts the peak bandwidth allows).
  long random_latency = 40;
  double random_interval = 2;
  double stream_bytes_per_cycle = 32;  // the 256-bit port at the kernel clock
};

// What one scan did, from the reference run.
struct HashWork {
  Outcome outcome = Outcome::Skipped;
  Counters counters{};
  std::uint32_t map_before = 0;    // map size when the scan started
  std::uint32_t map_slots = 0;     // the map table's slots (on the board: fixed, Params::hash_map_slots)
  std::uint32_t scan_slots = 0;    // the scan table's slots this scan used (esoc_scan_mask + 1)
  std::uint32_t registration_points = 0, iterations = 0;
};

struct HashStageCycles {
  double points = 0, scan = 0, merge = 0, refit = 0, rows = 0, sum = 0;
  double total = 0;
};

// Expected probes of linear probing at load `alpha` (Knuth): a key that is
// in the table, and one that is not.
double probes_hit(double alpha);
double probes_miss(double alpha);

HashStageCycles hash_scan_cycles(const HashWork& w, const HashAssumptions& a);

}  // namespace esoc::fpga
