#include "pipeline.hpp"

#include <chrono>
#include <stdexcept>

namespace esoc {

Pipeline::Pipeline(const Params& params, std::unique_ptr<MapEngine> engine)
    : params_(params), engine_(std::move(engine)), gate_(params) {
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
  const ScanPose at{pose, map_pose_, planar(pose), gate_.map_frame()};
  r.outcome = gate_.decide(at.planar);
  if (r.outcome == Outcome::Skipped) {
    r.map_size = map_size_;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  engine_->run(r.outcome, xyz, at);
  const Counters c = engine_->finish(&r.device_ms);
  // On a revisit only the map moved; the scan stages' slots are last scan's.
  if (r.outcome == Outcome::Revisit) r.counters[ESOC_C_MAP_SIZE] = c[ESOC_C_MAP_SIZE];
  else r.counters = c;
  r.latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  map_size_ = r.map_size = r.counters[ESOC_C_MAP_SIZE];
  map_pose_ = pose;
  started_ = true;
  return r;
}

std::vector<float> Pipeline::map(Frame frame) {
  if (!started_) throw std::logic_error("no scan has been mapped yet");
  return engine_->map(frame, map_pose_);
}

}  // namespace esoc
