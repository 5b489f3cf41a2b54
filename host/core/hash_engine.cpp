#include "hash_engine.hpp"

#include <algorithm>
#include <cmath>

#include "reference_backend.hpp"

namespace esoc {

HashEngine::HashEngine(const Params& params, std::unique_ptr<HashBackend> backend)
    : params_(params), backend_(std::move(backend)), registrar_(params) {}

void HashEngine::run(Outcome o, const std::vector<float>& xyz, const ScanPose& at) {
  if (o == Outcome::Revisit) return;  // the map is in the world frame: nothing moves
  backend_->hash_scan(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3), rigid_of(at.pose));
  backend_->hash_merge();
  map_empty_ = false;
}

RegistrationResult HashEngine::align(const std::vector<float>& xyz, const Pose3& prior, PriorSource source) {
  if (!registers()) return MapEngine::align(xyz, prior, source);
  RegistrationResult r;
  r.ran = true;
  r.pose = prior;
  r.max_distance_m = registrar_.max_distance(source);
  if (map_empty_) {
    r.fallback = kEmptyMapFallback;
    return r;
  }
  const std::vector<float> points = registration_points(params_, xyz);
  double sq = 0;
  for (const float v : points) sq += static_cast<double>(v) * v;
  const auto n = static_cast<std::uint32_t>(points.size() / 3);
  const double lever_arm_m = n > 0 ? std::sqrt(sq / n) : 0.0;
  const Pose3 start = source == PriorSource::None ? coarse_start(prior, points, n, lever_arm_m) : prior;
  backend_->set_registration_points(points);
  r = registrar_.align(*backend_, start, source, n, lever_arm_m);
  if (source == PriorSource::None && !r.fallback) r = best_basin(r, prior, n, lever_arm_m);
  if (r.fallback) {
    r.pose = prior;
  } else {
    const PoseChange correction = pose_change(prior, r.pose);  // against the prior, not the coarse start
    r.correction_m = correction.m;
    r.correction_deg = correction.deg;
  }
  return r;
}

Pose3 HashEngine::coarse_start(const Pose3& prior, const std::vector<float>& points, std::uint32_t n,
                               double lever_arm_m) {
  // The map's points about the prior, in its frame, as a scan taken there.
  const std::vector<float> local = transform_points(backend_->read_map(), prior.inverse());
  const auto map_points = static_cast<std::uint32_t>(local.size() / 3);
  Pose3 pose = prior;
  for (const double factor : {4.0, 2.0}) {
    Params p = params_;
    p.hash_leaf_m = factor * params_.hash_leaf_m;
    p.floor_z_m = -p.max_range_m;  // the map is above each scan's floor cut already
    p.raw_capacity = p.input_capacity = std::max(map_points, 1u);
    ReferenceHashBackend coarse(p);
    coarse.hash_scan(local.data(), map_points, rigid_of(prior));
    coarse.hash_merge();
    coarse.set_registration_points(points);
    const RegistrationResult level = Registrar(p).align(coarse, pose, PriorSource::None, n, lever_arm_m);
    if (!level.fallback) pose = level.pose;
  }
  // Only a move beyond the search's reach is the coarse levels' to make:
  // within it their larger voxels are the worse guide (on the simulated
  // room without poses, taken always: 2.57 % of the map off the surface
  // against 0.06 %).
  return pose_change(prior, pose).displacement(lever_arm_m) > 2.0 * params_.hash_leaf_m ? pose : prior;
}

RegistrationResult HashEngine::best_basin(const RegistrationResult& from_prior, const Pose3& prior,
                                          std::uint32_t n, double lever_arm_m) {
  // On the simulated streets, poses found from different starts in one
  // basin differ in support by at most 0.2 %; the world's basin beat a
  // convoy's by 1.4-7 %. Another pose must be 0.5 % better to be taken.
  constexpr double kOtherBasinMargin = 0.005;
  const double reach = registrar_.max_distance(PriorSource::None);
  RegistrationResult best = from_prior;
  double most = registrar_.support(*backend_, from_prior.pose) * (1 + kOtherBasinMargin);
  for (const Eigen::Vector3d& towards : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0)}) {
    Pose3 start = prior;
    start.translation() += prior.linear() * (reach * towards);
    const RegistrationResult other = registrar_.align(*backend_, start, PriorSource::None, n, lever_arm_m);
    if (other.fallback) continue;
    const double support = registrar_.support(*backend_, other.pose);
    if (support > most) {
      best = other;
      best.other_start = true;
      most = support;
    }
  }
  return best;
}

std::vector<float> HashEngine::map(Frame frame, const Pose3& map_pose) {
  const std::vector<float> world = backend_->read_map();
  return frame == Frame::World ? world : transform_points(world, map_pose.inverse());
}

}  // namespace esoc
