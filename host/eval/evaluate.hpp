// The whole evaluation of a map (issue: map accuracy): against the world model
// when there is one, else against the reference cloud; coverage of the surface
// the mapped scans observed; the naive baseline scored the same way.
#pragma once

#include <optional>
#include <vector>

#include "eval/quality.hpp"
#include "eval/reference.hpp"
#include "sim/world.hpp"

namespace esoc::eval {

struct Evaluation {
  CloudQuality map, baseline;
  std::size_t observed_points = 0, mapped_scans = 0;
};

// `odometry` are the poses the pipeline ran on, `truth` where the sensor was
// (the same poses when a sequence has no ground truth), `mapped` the indices
// of the scans the map integrated (init and integrated).
Evaluation evaluate(const std::vector<float>& map, ScanSource& scans, const std::vector<Pose3>& odometry,
                    const std::vector<Pose3>& truth, const std::vector<std::size_t>& mapped,
                    const std::optional<sim::World>& world, const Params& params, const QualityOptions& options);

}  // namespace esoc::eval
