#include "core/pipeline.hpp"

#include <chrono>
#include <stdexcept>

namespace esoc {

Pipeline::Pipeline(const Params& params, std::unique_ptr<MapEngine> engine, std::unique_ptr<Registrar> registrar)
    : params_(params),
      engine_(std::move(engine)),
      registrar_(std::move(registrar)),
      gate_(params.gate),
      prior_(params.registration),
      sweep_(params.scan) {
  params_.validate();
  if ((params_.registration.mode != Registration::Off) != (registrar_ != nullptr))
    throw std::logic_error("a pipeline registers exactly when its parameters say so");
}

ScanRecord Pipeline::process(std::size_t index, const std::vector<float>& raw, const std::optional<Pose3>& odometry,
                             double time_s, const std::vector<float>* point_times) {
  // Checked before the gate: a scan too large for the device is an error
  // wherever it is in the sequence, not only where the gate maps it.
  require_raw_fits(params_, raw.size() / 3);
  if (!odometry && !registrar_)
    throw std::invalid_argument("no odometry pose, and no registration to map the scan without one");
  ScanRecord r;
  r.index = index;
  r.points_in = static_cast<std::uint32_t>(raw.size() / 3);
  r.device_ms.fill(-1.0);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); };
  CropCounts crop;
  const Prior prior = registrar_ ? prior_.predict(odometry, time_s) : Prior{};
  const double step_s = time_s - last_time_s_;  // NaN unless both are known
  last_time_s_ = time_s;
  const std::optional<Pose3> step = step_to(prior, odometry);
  // The first motion known: the scans mapped before it are mapped again
  // deskewed under it (constant velocity), before this one aligns to them.
  if (step && sweep_.seeding())
    if (const auto size = sweep_.remap(*engine_, *step, step_s)) map_size_ = *size;
  const std::vector<float>& xyz = sweep_.prepare(raw, point_times, step, step_s, &crop, &r.deskewed);
  if (!registrar_ && odometry && last_odometry_)
    r.implausible_step = !plausible_step((last_odometry_->inverse() * *odometry).translation().norm(), step_s,
                                         params_.registration);
  last_odometry_ = odometry;
  // The gate decides on the registered pose (every scan is registered).
  if (registrar_) {
    r.registration = registrar_->register_scan(xyz, prior);
    r.pose = r.registration.pose;
  } else {
    r.pose = *odometry;
  }
  const ScanPose at{r.pose, map_pose_, planar(r.pose), gate_.map_frame()};
  // A pose registration does not stand behind is not mapped, and the gate
  // does not see it: the next scan triggers against the last mapped one.
  const Convergence convergence = r.registration.convergence;
  r.outcome = convergence == Convergence::Converged ? gate_.decide(at.planar) : Outcome::Unconverged;
  // The odometry counts on from a keyframe's pose, and from an alignment
  // the iteration bound cut short: the best pose known, nearer the truth
  // than its prior. A converged pose with an outlying residual may be a
  // false one: the odometry counts on from the last keyframe.
  if (registrar_)
    prior_.update(r.pose, odometry,
                  r.outcome != Outcome::Skipped && convergence != Convergence::WorseResidual, time_s);
  if (r.outcome == Outcome::Skipped || r.outcome == Outcome::Unconverged) {
    if (r.registration.ran) {
      engine_->finish(&r.device_ms);  // registration's times
      r.latency_ms = elapsed_ms();
    }
    r.map_size = map_size_;
    return r;
  }
  engine_->run(r.outcome, xyz, at);
  const Counters c = engine_->finish(&r.device_ms);
  // On a revisit only the map moved; the scan stages' slots are last scan's.
  if (r.outcome == Outcome::Revisit) {
    r.counters[ESOC_C_MAP_SIZE] = c[ESOC_C_MAP_SIZE];
  } else {
    r.counters = c;
    r.counters[ESOC_C_BLIND_ZONE] = crop.blind_zone;
    r.counters[ESOC_C_SELF_BOX] = crop.self_box;
  }
  r.latency_ms = elapsed_ms();
  map_size_ = r.map_size = r.counters[ESOC_C_MAP_SIZE];
  map_pose_ = r.pose;
  started_ = true;
  if (r.outcome != Outcome::Revisit) sweep_.keep_last(at);
  return r;
}

std::optional<Pose3> Pipeline::step_to(const Prior& prior, const std::optional<Pose3>& odometry) const {
  // The odometry's own step where it has one: the prior's is measured from
  // the last registered pose, and so carries that registration's
  // correction, which is no motion (a tilt correction taken for a tilting
  // sweep warps the scan, and the next registration tilts with it).
  if (odometry && last_odometry_ && !prior.odometry_jump && prior.source != PriorSource::Motion)
    return last_odometry_->inverse() * *odometry;
  if (!registrar_ || prior.source != PriorSource::Motion || !prior_.last()) return std::nullopt;
  return prior_.last()->inverse() * prior.pose;
}

std::vector<float> Pipeline::map(Frame frame) {
  if (!started_) throw std::logic_error("no scan has been mapped yet");
  return engine_->map(frame, map_pose_);
}

}  // namespace esoc
