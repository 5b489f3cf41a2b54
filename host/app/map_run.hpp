// A mapping run from an input to its outputs (esoc-lam map): the pipeline
// over every scan, the report, the trajectory and the snapshots streamed as
// it goes, the map at the end, all committed as one set (io/output_set).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/input.hpp"
#include "core/param_table.hpp"
#include "core/params.hpp"
#include "core/summary.hpp"
#include "opencl/cl_device.hpp"

namespace esoc::app {

struct MapRunOptions {
  InputSpec input;
  std::string out, report, trajectory, mcap;  // all but out: empty for none
  std::string trajectory_format = "kitti";  // kitti or tum
  std::string backend = "opencl";           // a backend_factory name
  std::string frame = "world";              // world or lidar
  OpenClOptions opencl;
  std::uint64_t max_scans = 0;  // 0: all
  std::uint64_t snapshot_every = 0;
  std::string snapshot_dir;  // with snapshot_every: the map every N mapped scans there
  // The parameters as given; the hash engine's are resolved again with the
  // first scan (resolve_params), which its platform defaults follow.
  std::vector<ParamSetting> settings;
};

struct MapRunResult {
  Params params;                       // as the run used them
  std::optional<PlatformGuess> guess;  // the hash engine's, from the first scan
  Summary summary;
  std::string device, source;  // the backend's device and the input as read
  bool has_poses = false;
  double wall_s = 0;
};

// Throws UsageError before any work for outputs that cannot be written or
// are inputs; std::runtime_error (nothing written) for bad input or an
// empty map.
MapRunResult run_mapping(const MapRunOptions& options);

// A snapshot's file name: map_NNNNNN.pcd, the scan's index.
std::string snapshot_name(const std::string& dir, std::size_t index);

}  // namespace esoc::app
