#include "core/paper_engine.hpp"

namespace esoc {

PaperEngine::PaperEngine(const Params& params, std::unique_ptr<PaperBackend> backend)
    : six_dof_(params.paper.map_transform_6dof), backend_(std::move(backend)) {}

void PaperEngine::run(Outcome o, const std::vector<float>& xyz, const ScanPose& at) {
  if (o != Outcome::Init) {  // step 5: the map into the scan's frame
    if (six_dof_) backend_->map_transform_rigid(relative_rigid(at.map_pose, at.pose));
    else backend_->map_transform(relative_motion(at.map_planar, at.planar));
  }
  if (o == Outcome::Revisit) return;  // step 1: a revisit adds nothing
  backend_->scope_limit(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3));
  backend_->quadrant_scatter();
  backend_->voxel_filter();
  if (o == Outcome::Init) backend_->map_init();
  else backend_->map_update();
}

std::vector<float> PaperEngine::map(Frame frame, const Pose3& map_pose) {
  std::vector<float> xyz = backend_->read_map();
  return frame == Frame::World ? transform_points(xyz, map_pose) : xyz;
}

}  // namespace esoc
