#include "eval/evaluate.hpp"

#include <memory>

#include "eval/nearest.hpp"

namespace esoc::eval {

Evaluation evaluate(const std::vector<float>& map, ScanSource& scans, const std::vector<Pose3>& odometry,
                    const std::vector<Pose3>& truth, const std::vector<std::size_t>& mapped_scans,
                    const std::optional<sim::World>& world, const Params& params, const QualityOptions& options) {
  // One pass over the scans: the reference cloud (truth poses, 2 cm) and the
  // naive baseline (odometry poses, 10 cm).
  VoxelAverage reference_grid(0.02), baseline_grid(0.10);
  accumulate(scans, params, {{truth, reference_grid, true}, {odometry, baseline_grid, false}});
  const std::vector<float> reference = reference_grid.centroids(), baseline = baseline_grid.centroids();

  std::vector<Eigen::Vector3d> mapped;
  for (const std::size_t i : mapped_scans) mapped.push_back(truth.at(i).translation());
  const std::vector<float> observed = within_range(reference, mapped, params.scan.max_range_m);

  SurfaceDistance surface;
  std::shared_ptr<Nearest> near_reference;
  if (world) {
    surface = [w = *world](const Eigen::Vector3d& p) { return sim::surface_distance(w, p); };
  } else {
    near_reference = std::make_shared<Nearest>(reference);
    surface = [near_reference](const Eigen::Vector3d& p) {
      return near_reference->distance(float(p.x()), float(p.y()), float(p.z()));
    };
  }
  Evaluation e;
  e.map = assess(map, surface, observed, options);
  e.baseline = assess(baseline, surface, observed, options);
  e.observed_points = observed.size() / 3;
  e.mapped_scans = mapped.size();
  return e;
}

}  // namespace esoc::eval
