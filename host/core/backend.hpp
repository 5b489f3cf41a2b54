// What every engine's backend shares: the counters block, the stage names
// the report times, and waiting for the device. The stages themselves are
// each engine's: paper_backend.hpp (semantics steps 2-7) and hash_backend.hpp
// (docs/hash-engine.md), implemented by the OpenCL kernels and by the CPU
// reference.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/esoc_counters.h"
#include "core/params.hpp"

namespace esoc {

using Counters = std::array<std::uint32_t, ESOC_C_COUNT>;

// A stage is the same work on every backend: the report's times compare.
enum class Stage {
  ScopeLimit, QuadrantScatter, VoxelQ1, VoxelQ2, VoxelQ3, VoxelQ4, MapInit, MapTransform, MapUpdate,
  HashScan,   // the hash engine: every point decided, the scan's voxels summed
  HashMerge,  // the hash engine: the scan's voxels into the map
  HashRefit,  // the hash engine: the planes around the new voxels fitted again
  Register,   // the hash engine: registration's normal equations, every iteration
};
constexpr int kStageCount = 13;
const char* stage_name(Stage s);

// Milliseconds per stage since the last finish(); negative where it did not run.
using StageTimes = std::array<double, kStageCount>;

// Throws std::length_error when a raw scan does not fit the raw buffer.
void require_raw_fits(const Params& params, std::size_t n);

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string describe() const = 0;
  // Waits for all work; returns the counters and, if asked, stage times.
  virtual Counters finish(StageTimes* times) = 0;
};

}  // namespace esoc
