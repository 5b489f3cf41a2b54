// The on-chip resources the FPGA variant of the kernels needs, derived from
// the capacities and data widths, against the Cyclone V 5CSEMA5F31C6 and the
// paper's Table 1. An estimate: `aoc -report` has the real numbers.
#pragma once

#include <string>
#include <vector>

#include "core/params.hpp"

namespace esoc::fpga {

// Cyclone V 5CSEMA5F31C6 (paper 5.1, Intel's device table).
constexpr long kM10kBlocks = 397;
constexpr long kM10kBits = 10240;
constexpr long kMemoryBits = kM10kBlocks * kM10kBits;  // 4,065,280
constexpr long kDspBlocks = 87;
constexpr long kAlms = 32070;
// The paper's Table 1 (VHDL design at 50 MHz).
constexpr double kPaperMemoryShare = 0.80;
constexpr long kPaperDsps = 43;
constexpr double kPaperAlmShare = 0.69;

struct Memory {
  std::string name;
  long depth = 0, width = 0;  // words x bits
  int copies = 1;             // replicas for read ports
  long bits() const { return depth * width * copies; }
  long blocks() const;        // M10K blocks in the best width/depth mode
};

// Blocks for one copy: an M10K is 256x40, 512x20, 1024x10, 2048x5, 4096x2 or 8192x1.
long m10k_blocks(long depth, long width);

// DSP blocks a kernel's multipliers take: one per FP32 multiplier (a
// 24 x 24 mantissa product in the block's 27 x 27 mode); Cyclone V has no
// hard floating point, so adds, compares, conversions and divisions go to
// ALMs. Products by a power of two are exponent adds (no block).
struct DspUse {
  std::string name;
  long dsps = 0;
};

struct Budget {
  std::vector<Memory> memories;
  std::vector<DspUse> dsp_uses;
  long dsps() const;
  double bsp_reserve = 0.10;  // share of M10K the BSP and memory interconnect take (assumed)
  long memory_bits() const;
  long memory_blocks() const;
  long blocks_available() const;
  bool fits() const;
  std::vector<std::string> problems() const;  // empty when it fits
};

struct DesignOptions {
  int voxel_units = 1;   // voxel filter pipelines (4 runs the quadrants concurrently, 4x its memory)
  bool six_dof = true;   // whether the rigid transform kernel is built
  double bsp_reserve = 0.10;
};

Budget budget(const Params& params, const DesignOptions& options);

// The hash engine's program (kernels/hash/): its tables live in DDR (see
// cycles.hpp), so its cost is DSP blocks. The key hash is xor, subtract and
// rotate (no block); the products of a plane fit and of a registration row
// that run once per fit or per point share their multipliers in loops
// (ESOC_ONE_AT_A_TIME).
Budget hash_budget(double bsp_reserve);

}  // namespace esoc::fpga
