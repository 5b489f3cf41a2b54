// The device side of the pipeline: the stages of semantics steps 2-7 on
// buffers allocated once at capacity. Implemented by the OpenCL kernels and
// by the CPU reference; the host logic (gate, motion, export) is shared.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "esoc_counters.h"
#include "esoc_hash.h"
#include "esoc_point.h"
#include "params.hpp"

namespace esoc {

using Counters = std::array<std::uint32_t, ESOC_C_COUNT>;

enum class Stage {
  ScopeLimit, QuadrantScatter, VoxelQ1, VoxelQ2, VoxelQ3, VoxelQ4, MapInit, MapTransform, MapUpdate,
  HashPoints, HashScan, HashMerge,  // the hash engine
};
constexpr int kStageCount = 12;
const char* stage_name(Stage s);

// Milliseconds per stage since the last finish(); negative where it did not run.
using StageTimes = std::array<double, kStageCount>;

// The buffers of the pipeline, in the layout the kernels use: packed xyz,
// quadrant q at offset q * capacity.
struct StageBuffers {
  std::vector<float> kept;                // input_capacity x 3
  std::vector<std::int32_t> quadrants;    // 4 x quadrant_capacity x 3
  std::vector<std::int32_t> voxels;       // 4 x voxel_capacity x 3
  std::vector<float> map;                 // map_capacity x 3
  Counters counters{};
};

StageBuffers allocate_buffers(const Params& params);

// The hash engine's tables (empty for the paper's engine).
struct HashTables {
  std::vector<esoc_scan_slot> scan;  // hash_scan_slots, free unless marked with scan_number
  std::vector<esoc_voxel_sum> sums;  // input_capacity: the scan's voxels, first seen first
  std::vector<esoc_map_slot> map;    // hash_map_slots
  std::uint32_t scan_number = 0;     // the current scan's; no slot of a scan holds 0
};

HashTables allocate_hash_tables(const Params& params);

// The number the next scan marks its scan-table slots with (a slot marked
// otherwise is free, so the table need not be cleared between scans). True
// when the number starts over at 1, at the first scan and after 2^32 - 1
// scans: the caller then frees every slot (free_scan_slot) first.
bool advance_scan_number(std::uint32_t& number);
// A free scan-table slot (key ESOC_EMPTY_KEY, scan 0).
esoc_scan_slot free_scan_slot();

// The occupied map slots' points in key order (packed xyz): a deterministic
// export, whatever the table layout.
std::vector<float> hash_map_points(const std::vector<esoc_map_slot>& map);

// Throw std::length_error when a raw scan does not fit the raw buffer, or a
// map (packed xyz) the map buffer.
void require_raw_fits(const Params& params, std::size_t n);
void require_map_fits(const Params& params, const std::vector<float>& xyz);

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string describe() const = 0;

  // The stages, called in data order. The OpenCL backend only enqueues and
  // overlaps what the data allows; results are visible after finish().
  virtual void scope_limit(const float* xyz, std::uint32_t n) = 0;
  virtual void quadrant_scatter() = 0;
  virtual void voxel_filter() = 0;  // the four quadrants, independently
  virtual void map_init() = 0;
  virtual void map_transform(const esoc_motion& motion) = 0;
  virtual void map_transform_rigid(const esoc_rigid& motion) = 0;  // 6-DoF mode
  virtual void map_update() = 0;

  // The hash engine (Engine::Hash): a raw scan (scope-limited on the way)
  // into the scan's voxels through its pose, then those into the world-frame map.
  virtual void hash_scan(const float* xyz, std::uint32_t n, const esoc_rigid& world_from_lidar) = 0;
  virtual void hash_merge() = 0;
  // The hash engine's map, world frame, in key order (hash_map_points).
  virtual std::vector<float> read_hash_map() = 0;

  // Replaces the map (packed xyz); for tests and for resuming a map.
  virtual void load_map(const std::vector<float>& xyz) = 0;

  // Waits for all work; returns the counters and, if asked, stage times.
  virtual Counters finish(StageTimes* times) = 0;

  // The map's points (packed xyz, map size of them), read back on request.
  virtual std::vector<float> read_map() = 0;
  // Every buffer, for the tests that compare backends stage by stage.
  virtual StageBuffers read_buffers() = 0;
};

}  // namespace esoc
