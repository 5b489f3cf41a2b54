#include "core/hash_engine.hpp"

namespace esoc {

HashEngine::HashEngine(std::unique_ptr<HashBackend> backend, HashBackendMaker remake, Params params)
    : backend_(std::move(backend)), remake_(std::move(remake)), params_(std::move(params)) {}

bool HashEngine::restart() {
  if (!remake_) return false;
  backend_ = remake_(params_);
  empty_ = true;
  return true;
}

void HashEngine::run(Outcome o, const std::vector<float>& xyz, const ScanPose& at) {
  if (o == Outcome::Revisit) return;  // the map is in the world frame: nothing moves
  backend_->hash_scan(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3), rigid_of(at.pose));
  backend_->hash_merge();
  empty_ = false;
}

std::vector<float> HashEngine::map(Frame frame, const Pose3& map_pose) {
  const std::vector<float> world = backend_->read_map();
  return frame == Frame::World ? world : transform_points(world, map_pose.inverse());
}

}  // namespace esoc
