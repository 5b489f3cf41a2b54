#include "resources.hpp"

#include <algorithm>
#include <cmath>

namespace esoc::fpga {

long m10k_blocks(long depth, long width) {
  static const long modes[][2] = {{256, 40}, {512, 20}, {1024, 10}, {2048, 5}, {4096, 2}, {8192, 1}};
  long best = -1;
  for (const auto& m : modes) {
    const long n = ((depth + m[0] - 1) / m[0]) * ((width + m[1] - 1) / m[1]);
    if (best < 0 || n < best) best = n;
  }
  return best;
}

long Memory::blocks() const { return m10k_blocks(depth, width) * copies; }

long Budget::dsps() const {
  long d = 0;
  for (const auto& u : dsp_uses) d += u.dsps;
  return d;
}

long Budget::memory_bits() const {
  long b = 0;
  for (const auto& m : memories) b += m.bits();
  return b;
}

long Budget::memory_blocks() const {
  long b = 0;
  for (const auto& m : memories) b += m.blocks();
  return b;
}

long Budget::blocks_available() const {
  return static_cast<long>(std::floor(kM10kBlocks * (1.0 - bsp_reserve)));
}

std::vector<std::string> Budget::problems() const {
  std::vector<std::string> out;
  if (memory_blocks() > blocks_available())
    out.push_back("needs " + std::to_string(memory_blocks()) + " M10K blocks, " + std::to_string(blocks_available()) +
                  " are left after the BSP reserve");
  if (memory_bits() > kMemoryBits)
    out.push_back("needs " + std::to_string(memory_bits()) + " memory bits, the device has " + std::to_string(kMemoryBits));
  if (dsps() > kDspBlocks)
    out.push_back("needs " + std::to_string(dsps()) + " DSP blocks, the device has " + std::to_string(kDspBlocks));
  return out;
}

bool Budget::fits() const { return problems().empty(); }

Budget budget(const Params& p, const DesignOptions& o) {
  Budget b;
  b.bsp_reserve = o.bsp_reserve;
  const long point = 96;  // three 32-bit coordinates, the paper's word
  // The FPGA variant's on-chip memories (kernels/*.cl under ESOC_ONCHIP).
  // Each voxel filter pipeline reads its points at two places (anchor and
  // candidate) and the consumed flags at two: aoc gives each read site a port,
  // two M10K copies for a dual-read memory.
  for (int u = 0; u < o.voxel_units; ++u) {
    const std::string unit = o.voxel_units > 1 ? " " + std::to_string(u + 1) : "";
    b.memories.push_back({"voxel_filter points (mem_quadrant)" + unit, long(p.paper.quadrant_capacity), point, 2});
    b.memories.push_back({"voxel_filter consumed flags" + unit, long(p.paper.quadrant_capacity), 8, 2});
  }
  // The map update searches and writes the map copy: one read, one write port.
  b.memories.push_back({"map_update map (map_memory)", long(p.scan.map_capacity), point, 1});
  b.dsp_uses = {
      {"scope_limit: x*x, y*y, z*z, in both passes", 2 * 3},
      {"quadrant_scatter: v * scale", 3},
      {"map_init: v * inv_scale", 3},
      {"map_transform: cos*tx, sin*ty, cos*ty, sin*tx", 4},
      {"map_update: v * inv_scale", 3},
  };
  if (o.six_dof) b.dsp_uses.push_back({"map_transform_rigid: the 3x3 rotation", 9});
  return b;
}

Budget hash_budget(double bsp_reserve) {
  Budget b;
  b.bsp_reserve = bsp_reserve;
  // Counted from the per-point functions each kernel calls (kernels/common/),
  // a multiplier per product the kernel computes: aoc builds each operation
  // of a pipelined loop in its own hardware, whichever loop it is in, and a
  // loop kept rolled (ESOC_ONE_AT_A_TIME) once for all its iterations. Index
  // arithmetic on loop counters below 32 is taken to be logic.
  b.dsp_uses = {
      {"hash_points: scope x*x y*y z*z, floor z*scale, rotation 9, key w*inv_leaf 3, fixed w*scale 3",
       3 + 1 + 9 + 3 + 3},
      {"hash_scan: none (the key hash is xor, subtract, rotate)", 0},
      {"hash_merge: centroid to metres 3", 3},
      {"hash_refit: covariance sums 6, mean 1, covariance 2, power step 3, norm 1, C v 3, least 1, "
       "squares 2 + 1, gap 1, flatness 1, normal 1, offset 1",
       6 + 1 + 2 + 3 + 1 + 3 + 1 + 2 + 1 + 1 + 1 + 1 + 1},
      {"register_rows: rotation 9, key 3, distance 3, residual 3 + 1, weight 1, lever 2, rows 1 + 6 + 1, "
       "w r^2 2",
       9 + 3 + 3 + 3 + 1 + 1 + 2 + 1 + 6 + 1 + 2},
      {"register_sum: 64-bit integer adds", 0},
  };
  return b;
}

}  // namespace esoc::fpga
