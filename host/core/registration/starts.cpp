#include "core/registration/starts.hpp"

#include <algorithm>

#include "core/map_engine.hpp"
#include "core/registration/aligner.hpp"
#include "core/registration/gauss_newton.hpp"
#include "core/registration/search_distance.hpp"

namespace esoc {

Pose3 coarse_start(const Params& params, HashBackend& map, const HashBackendMaker& make_level, const Pose3& prior,
                   const RegistrationPoints& points) {
  // The map's points about the prior, in its frame, as a scan taken there.
  const std::vector<float> local = transform_points(map.read_map(), prior.inverse());
  const auto map_points = static_cast<std::uint32_t>(local.size() / 3);
  Pose3 pose = prior;
  for (const double factor : {8.0, 4.0, 2.0}) {
    // A voxel wider than a tenth of the scope holds no structure to align
    // to (a room's walls, 6 m apart, in 0.8 m voxels).
    if (factor * params.hash.leaf_m > params.scan.max_range_m / 10) continue;
    Params p = params;
    p.hash.leaf_m = factor * params.hash.leaf_m;
    p.scan.floor_z_m = -p.scan.max_range_m;  // the map is above each scan's floor cut already
    // Room for the whole map as one scan, none of it decimated; at least the
    // run's own capacity, so that an OpenCL level reuses the run's program.
    p.scan.raw_capacity = p.scan.input_capacity = std::max(map_points, params.scan.input_capacity);
    const std::unique_ptr<HashBackend> level = make_level(p);
    level->hash_scan(local.data(), map_points, rigid_of(prior));
    level->hash_merge();
    level->set_registration_points(points.xyz);
    const RegistrationResult r =
        align_to_map(p.registration, *level, pose, PriorSource::None, points,
                     SearchDistance(p.registration, p.hash).for_prior(PriorSource::None));
    if (!r.fallback) pose = r.pose;
  }
  return pose_change(prior, pose).displacement(points.lever_arm_m) > 2.0 * params.hash.leaf_m ? pose : prior;
}

RegistrationResult other_starts(const Params& params, HashBackend& map, const RegistrationResult& from_prior,
                                const Pose3& prior, const RegistrationPoints& points) {
  // Poses found from different starts in one basin differ in support by a
  // few tenths of a percent; another basin must be this much better
  // (docs/registration.md has the streets' figures).
  constexpr double kOtherBasinMargin = 0.005;
  const double reach = SearchDistance(params.registration, params.hash).reach();
  RegistrationResult best = from_prior;
  double most = support(map, from_prior.pose, reach) * (1 + kOtherBasinMargin);
  for (const Eigen::Vector3d& towards : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}) {
    Pose3 start = prior;
    start.translation() += prior.linear() * (reach * towards);
    const RegistrationResult other = align_to_map(params.registration, map, start, PriorSource::None, points, reach);
    if (other.fallback) continue;
    const double s = support(map, other.pose, reach);
    if (s > most) {
      best = other;
      best.other_start = true;
      most = s;
    }
  }
  return best;
}

}  // namespace esoc
