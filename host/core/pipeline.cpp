#include "core/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/deskew.hpp"
#include "core/sensor_crop.hpp"

namespace esoc {
namespace {

// A sweep whose motion moves its points less than this is taken as it is:
// 2.5 times the range noise of an RS-16 or an HDL-64E (2 cm), within which
// a smear is lost in the noise, while a deskew from a noisy motion guess
// is a warp of its own (a ground robot's straight run, 2.5 cm a sweep).
constexpr double kLeastSmearM = 0.05;
// The scans kept to map again once a motion is known: a run with no
// odometry knows one from its third scan.
constexpr std::size_t kMostSeeds = 4;

}  // namespace

Pipeline::Pipeline(const Params& params, std::unique_ptr<MapEngine> engine, std::unique_ptr<Registrar> registrar)
    : params_(params),
      engine_(std::move(engine)),
      registrar_(std::move(registrar)),
      gate_(params.gate),
      prior_(params.registration),
      seeding_(params.scan.deskew == Deskew::Auto) {
  params_.validate();
  if ((params_.registration.mode != Registration::Off) != (registrar_ != nullptr))
    throw std::logic_error("a pipeline registers exactly when its parameters say so");
}

const char* deskewed_name(Deskewed d) {
  switch (d) {
    case Deskewed::No: return "none";
    case Deskewed::Times: return "times";
    case Deskewed::Azimuth: return "azimuth";
  }
  return "unknown";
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
  if (step_s > 0) sweep_s_ = std::min(sweep_s_, step_s);
  last_time_s_ = time_s;
  const std::optional<Pose3> step = step_to(prior, odometry);
  // The first motion known: the scans mapped before it are mapped again
  // deskewed under it (constant velocity), before this one aligns to them.
  if (step && seeding_) {
    const bool any = std::any_of(seeds_.begin(), seeds_.end(),
                                 [&](const Seed& seed) { return smeared(seed.along, seed.from, *step, step_s); });
    if (any) remap_seeds(*step, step_s);
    seeding_ = false;
  }
  const std::vector<float>& xyz = prepared(raw, point_times, step, step_s, &crop, &r.deskewed);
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
  if (seeding_ && r.outcome != Outcome::Revisit) {
    if (seeds_.size() < kMostSeeds) {
      seeds_.push_back({xyz, along_from_ != Deskewed::No ? along_ : std::vector<float>{}, along_from_, at});
    } else {  // no motion in sight: the seeds stay as they were taken
      seeding_ = false;
      seeds_.clear();
    }
  }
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

const std::vector<float>& Pipeline::prepared(const std::vector<float>& raw, const std::vector<float>* point_times,
                                             const std::optional<Pose3>& step, double step_s, CropCounts* crop,
                                             Deskewed* deskewed) {
  // While seeding, a scan's times are kept even with no motion to deskew by.
  const bool times_wanted = params_.scan.deskew == Deskew::Auto && (step || seeding_);
  if (!prepares(params_.scan) && !times_wanted) return raw;
  prepared_.assign(raw.begin(), raw.end());
  // Each point's time (seconds) or its place in the sweep (sweeps), taken
  // before the crops: the azimuth order is the sensor's own.
  along_from_ = Deskewed::No;
  along_.clear();
  if (times_wanted && point_times && point_times->size() == raw.size() / 3) {
    along_ = *point_times;
    along_from_ = Deskewed::Times;
  } else if (times_wanted) {
    along_ = phases_from_azimuth(raw);
    if (!along_.empty()) along_from_ = Deskewed::Azimuth;
  }
  *crop = prepare_scan(prepared_, params_.scan, along_from_ != Deskewed::No ? &along_ : nullptr);
  if (step && along_from_ != Deskewed::No && deskew_under(prepared_, along_, along_from_, *step, step_s))
    *deskewed = along_from_;
  return prepared_;
}

double Pipeline::steps_per_unit(Deskewed from, double step_s) const {
  if (from == Deskewed::Times) return step_s > 0 ? 1.0 / step_s : 0.0;
  return azimuth_steps_per_sweep(step_s, sweep_s_);
}

bool Pipeline::smeared(const std::vector<float>& along, Deskewed from, const Pose3& step, double step_s) const {
  const double unit = steps_per_unit(from, step_s);
  if (along.empty() || unit == 0) return false;
  const auto [earliest, latest] = std::minmax_element(along.begin(), along.end());
  const double span = (*latest - *earliest) * unit;  // the sweep, in steps
  return smear_m(step, span, params_.scan.max_range_m / 2) >= kLeastSmearM;
}

bool Pipeline::deskew_under(std::vector<float>& xyz, std::vector<float> along, Deskewed from, const Pose3& step,
                            double step_s) const {
  if (!smeared(along, from, step, step_s)) return false;
  const double unit = steps_per_unit(from, step_s);
  for (float& f : along) f = static_cast<float>(f * unit);
  deskew(xyz, along, step);
  return true;
}

void Pipeline::remap_seeds(const Pose3& step, double step_s) {
  if (!engine_->restart()) return;
  StageTimes ignored{};
  for (Seed& seed : seeds_) {
    if (seed.from != Deskewed::No) deskew_under(seed.xyz, seed.along, seed.from, step, step_s);
    engine_->run(Outcome::Integrated, seed.xyz, seed.at);
    map_size_ = engine_->finish(&ignored)[ESOC_C_MAP_SIZE];
  }
  seeds_.clear();
}

std::vector<float> Pipeline::map(Frame frame) {
  if (!started_) throw std::logic_error("no scan has been mapped yet");
  return engine_->map(frame, map_pose_);
}

}  // namespace esoc
