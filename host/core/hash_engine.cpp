#include "hash_engine.hpp"

#include <cmath>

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
    r.fallback = "empty map";
    return r;
  }
  const std::vector<float> points = registration_points(params_, xyz);
  double sq = 0;
  for (const float v : points) sq += static_cast<double>(v) * v;
  const auto n = static_cast<std::uint32_t>(points.size() / 3);
  backend_->set_registration_points(points);
  return registrar_.align(*backend_, prior, source, n, n > 0 ? std::sqrt(sq / n) : 0.0);
}

std::vector<float> HashEngine::map(Frame frame, const Pose3& map_pose) {
  const std::vector<float> world = backend_->read_map();
  return frame == Frame::World ? world : transform_points(world, map_pose.inverse());
}

}  // namespace esoc
