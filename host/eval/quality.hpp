// How good a map is: its error against the true surface and its coverage of
// the observed surface, with its size, extent and spacing.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace esoc::eval {

// Distance from a point to the true surface.
using SurfaceDistance = std::function<double(const Eigen::Vector3d&)>;

struct QualityOptions {
  double error_threshold_m = 0.05;   // a map point farther than this from the truth is an error
  double coverage_radius_m = 0.15;   // an observed point this close to a map point is covered
};

struct CloudQuality {
  std::size_t points = 0;
  double error_share = 0;     // map points off the true surface
  double mean_error_m = 0;    // mean distance to the true surface
  double coverage_share = 0;  // observed surface points with a map point near
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();
  double mean_spacing_m = 0;  // mean distance from a map point to its nearest other
};

// Throws std::invalid_argument for an empty map or an empty observed surface:
// neither has a meaningful score.
CloudQuality assess(const std::vector<float>& map, const SurfaceDistance& truth, const std::vector<float>& observed,
                    const QualityOptions& options);

}  // namespace esoc::eval
