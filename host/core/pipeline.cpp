#include "core/pipeline.hpp"

#include <chrono>
#include <stdexcept>

#include "core/sensor_crop.hpp"

namespace esoc {

Pipeline::Pipeline(const Params& params, std::unique_ptr<MapEngine> engine, std::unique_ptr<Registrar> registrar)
    : params_(params),
      engine_(std::move(engine)),
      registrar_(std::move(registrar)),
      gate_(params.gate),
      prior_(params.registration) {
  params_.validate();
  if ((params_.registration.mode != Registration::Off) != (registrar_ != nullptr))
    throw std::logic_error("a pipeline registers exactly when its parameters say so");
}

ScanRecord Pipeline::process(std::size_t index, const std::vector<float>& raw, const std::optional<Pose3>& odometry,
                             double time_s) {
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
  const std::vector<float>& xyz = prepared(raw, &crop);
  // The gate decides on the registered pose (every scan is registered).
  if (registrar_) {
    r.registration = registrar_->register_scan(xyz, prior_.predict(odometry, time_s));
    r.pose = r.registration.pose;
  } else {
    r.pose = *odometry;
  }
  const ScanPose at{r.pose, map_pose_, planar(r.pose), gate_.map_frame()};
  r.outcome = gate_.decide(at.planar);
  if (registrar_) prior_.update(r.pose, odometry, r.outcome != Outcome::Skipped, time_s);
  if (r.outcome == Outcome::Skipped) {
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
  return r;
}

const std::vector<float>& Pipeline::prepared(const std::vector<float>& raw, CropCounts* crop) {
  if (!prepares(params_.scan)) return raw;
  prepared_.assign(raw.begin(), raw.end());
  *crop = prepare_scan(prepared_, params_.scan);
  return prepared_;
}

std::vector<float> Pipeline::map(Frame frame) {
  if (!started_) throw std::logic_error("no scan has been mapped yet");
  return engine_->map(frame, map_pose_);
}

}  // namespace esoc
