#include "pipeline.hpp"

#include <chrono>
#include <stdexcept>

namespace esoc {

Pipeline::Pipeline(const Params& params, std::unique_ptr<Backend> backend)
    : params_(params), backend_(std::move(backend)), gate_(params) {
  params_.validate();
}

ScanRecord Pipeline::process(std::size_t index, const std::vector<float>& xyz, const Pose3& pose) {
  // Checked before the gate: a scan too large for the device is an error
  // wherever it is in the sequence, not only where the gate maps it.
  require_raw_fits(params_, xyz.size() / 3);
  ScanRecord r;
  r.index = index;
  r.points_in = static_cast<std::uint32_t>(xyz.size() / 3);
  r.device_ms.fill(-1.0);
  const PlanarPose previous = gate_.map_frame();
  const PlanarPose current = planar(pose);
  r.outcome = gate_.decide(current);
  if (r.outcome == Outcome::Skipped) {
    r.map_size = map_size_;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (params_.engine == Engine::Hash) enqueue_hash_engine(r.outcome, xyz, pose);
  else enqueue_paper_engine(r.outcome, xyz, relative_motion(previous, current), relative_rigid(map_pose_, pose));
  const Counters c = backend_->finish(&r.device_ms);
  // On a revisit only the map moved; the scan stages' slots are last scan's.
  if (r.outcome == Outcome::Revisit) r.counters[ESOC_C_MAP_SIZE] = c[ESOC_C_MAP_SIZE];
  else r.counters = c;
  r.latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  map_size_ = r.map_size = r.counters[ESOC_C_MAP_SIZE];
  map_pose_ = pose;
  started_ = true;
  return r;
}

void Pipeline::enqueue_paper_engine(Outcome o, const std::vector<float>& xyz, const esoc_motion& planar_motion,
                                    const esoc_rigid& rigid_motion) {
  if (o != Outcome::Init) {
    if (params_.six_dof) backend_->map_transform_rigid(rigid_motion);
    else backend_->map_transform(planar_motion);
  }
  if (o == Outcome::Revisit) return;
  backend_->scope_limit(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3));
  backend_->quadrant_scatter();
  backend_->voxel_filter();
  if (o == Outcome::Init) backend_->map_init();
  else backend_->map_update();
}

void Pipeline::enqueue_hash_engine(Outcome o, const std::vector<float>& xyz, const Pose3& pose) {
  if (o == Outcome::Revisit) return;  // the map is in the world frame: nothing moves
  backend_->hash_scan(xyz.data(), static_cast<std::uint32_t>(xyz.size() / 3), rigid_of(pose));
  backend_->hash_merge();
}

std::vector<float> Pipeline::map(Frame frame) {
  if (!started_) throw std::logic_error("no scan has been mapped yet");
  if (params_.engine == Engine::Hash) {
    const std::vector<float> world = backend_->read_hash_map();
    return frame == Frame::World ? world : transform_points(world, map_pose_.inverse());
  }
  std::vector<float> xyz = backend_->read_map();
  return frame == Frame::World ? transform_points(xyz, map_pose_) : xyz;
}

std::vector<float> transform_points(const std::vector<float>& xyz, const Pose3& pose) {
  std::vector<float> out(xyz.size());
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const Eigen::Vector3d p = pose * Eigen::Vector3d(xyz[i], xyz[i + 1], xyz[i + 2]);
    out[i] = static_cast<float>(p.x());
    out[i + 1] = static_cast<float>(p.y());
    out[i + 2] = static_cast<float>(p.z());
  }
  return out;
}

}  // namespace esoc
