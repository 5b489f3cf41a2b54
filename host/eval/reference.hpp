// What a map is judged against when there is no world model, and what it is
// compared with: clouds accumulated from every scan of a sequence.
#pragma once

#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/scan_source.hpp"
#include "eval/voxel_grid.hpp"

namespace esoc::eval {

// Where accumulated points go: placed with `poses`, averaged in `grid`;
// `deskewed`: each scan first moved out of its sweep under the motion
// between its pose and the last (the truth's: where the rays met the world).
struct Placement {
  const std::vector<Pose3>& poses;
  VoxelAverage& grid;
  bool deskewed = false;
};

// Every scan, its elevation corrected, scope-limited and floor-cut as the
// pipeline does (finite, range <= R, z >= floor in the LiDAR frame), into
// each placement: with the ground-truth poses on 2 cm the reference cloud,
// with the odometry on 10 cm the naive baseline. One pass over the scans
// serves them all. Each scan is placed with the poses at its index.
void accumulate(ScanSource& scans, const Params& params, const std::vector<Placement>& into);

// The scans the pipeline maps (init and integrated) for these odometry poses.
std::vector<std::size_t> mapped_scans(const std::vector<Pose3>& odometry, const Params& params);

// The points of `cloud` within `range` of any of `positions`: the surface the
// mapped scans observed.
std::vector<float> within_range(const std::vector<float>& cloud, const std::vector<Eigen::Vector3d>& positions,
                                double range);

}  // namespace esoc::eval
