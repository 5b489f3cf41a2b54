// How far an estimated trajectory is from the truth: absolute trajectory
// error (RMSE of the positions) after the rigid alignment that fits them best
// (Umeyama, no scale) and after aligning the first poses alone, and relative
// error over stretches of path (KITTI's odometry metric: for every start,
// the first pose at least d metres of true path later; the error of the
// estimated relative motion against the true one).
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace esoc::eval {

struct RelativeError {
  double length_m = 0;         // the stretch
  std::size_t pairs = 0;       // stretches measured (0: the path is shorter)
  double translation_pct = 0;  // mean |translation error| / length, in per cent
  double rotation_deg_per_m = 0;
};

struct TrajectoryError {
  std::size_t poses = 0;
  double path_m = 0;                 // length of the true path
  double ate_aligned_m = 0;          // after the best rigid alignment
  double ate_first_m = 0;            // after aligning the first poses
  std::vector<RelativeError> relative;
};

// `estimate[i]` and `truth[i]` are the same scan's; both in frames of their
// own (aligned here). Throws when the sizes differ or fewer than 2 poses.
TrajectoryError trajectory_error(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth,
                                 const std::vector<double>& lengths_m = {1.0, 10.0});

}  // namespace esoc::eval
