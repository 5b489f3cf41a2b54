#include "core/sweep_deskew.hpp"

#include <algorithm>

#include "core/deskew.hpp"

namespace esoc {
namespace {

// A sweep whose motion moves its points less than this is taken as it is:
// 2.5 times the range noise of an RS-16 or an HDL-64E (2 cm), within which
// a smear is lost in the noise, while a deskew from a noisy motion guess
// is a warp of its own (a ground robot's straight run, 2.5 cm a sweep).
constexpr double kLeastSmearM = 0.05;
// The scans kept to map again once a motion is known: a run with no
// odometry knows one from its third scan.
constexpr std::size_t kMostKept = 4;

}  // namespace

const char* deskewed_name(Deskewed d) {
  switch (d) {
    case Deskewed::No: return "none";
    case Deskewed::Times: return "times";
    case Deskewed::Azimuth: return "azimuth";
  }
  return "unknown";
}

SweepDeskew::SweepDeskew(const ScanParams& scan) : scan_(scan), seeding_(scan.deskew == Deskew::Auto) {}

const std::vector<float>& SweepDeskew::prepare(const std::vector<float>& raw, const std::vector<float>* point_times,
                                               const std::optional<Pose3>& step, double step_s, CropCounts* crop,
                                               Deskewed* deskewed) {
  if (step_s > 0) sweep_s_ = std::min(sweep_s_, step_s);
  // While seeding, a scan's times are kept even with no motion to deskew by.
  const bool times_wanted = scan_.deskew == Deskew::Auto && (step || seeding_);
  if (!prepares(scan_) && !times_wanted) return raw;
  prepared_.assign(raw.begin(), raw.end());
  // Each point's time (seconds) or its place in the sweep (sweeps), taken
  // before the crops: the azimuth order is the sensor's own.
  along_from_ = Deskewed::No;
  along_.clear();
  if (times_wanted && point_times && point_times->size() == raw.size() / 3) {
    along_ = *point_times;
    along_from_ = Deskewed::Times;
  } else if (times_wanted && (!step || azimuth_smears(*step, step_s))) {
    phases_from_azimuth(raw, along_);
    if (!along_.empty()) along_from_ = Deskewed::Azimuth;
  }
  *crop = prepare_scan(prepared_, scan_, along_from_ != Deskewed::No ? &along_ : nullptr);
  if (step && along_from_ != Deskewed::No && deskew_under(prepared_, along_, along_from_, *step, step_s))
    *deskewed = along_from_;
  return prepared_;
}

void SweepDeskew::keep_last(const ScanPose& at) {
  if (!seeding_) return;
  if (kept_.size() == kMostKept) {  // no motion in sight: they stay as they were taken
    seeding_ = false;
    kept_.clear();
    return;
  }
  kept_.push_back({prepared_, along_from_ != Deskewed::No ? along_ : std::vector<float>{}, along_from_, at});
}

std::optional<std::uint32_t> SweepDeskew::remap(MapEngine& engine, const Pose3& step, double step_s) {
  seeding_ = false;
  const bool any = std::any_of(kept_.begin(), kept_.end(),
                               [&](const Kept& k) { return smeared(k.along, k.from, step, step_s); });
  std::optional<std::uint32_t> size;
  if (any && engine.restart()) {
    StageTimes ignored{};
    for (Kept& k : kept_) {
      if (k.from != Deskewed::No) deskew_under(k.xyz, k.along, k.from, step, step_s);
      engine.run(Outcome::Integrated, k.xyz, k.at);
      size = engine.finish(&ignored)[ESOC_C_MAP_SIZE];
    }
  }
  kept_.clear();
  return size;
}

double SweepDeskew::steps_per_unit(Deskewed from, double step_s) const {
  if (from == Deskewed::Times) return step_s > 0 ? 1.0 / step_s : 0.0;
  return azimuth_steps_per_sweep(step_s, sweep_s_);
}

bool SweepDeskew::azimuth_smears(const Pose3& step, double step_s) const {
  const double sweep = steps_per_unit(Deskewed::Azimuth, step_s);  // azimuth phases span one sweep
  return sweep > 0 && smear_m(step, sweep, scan_.max_range_m / 2) >= kLeastSmearM;
}

bool SweepDeskew::smeared(const std::vector<float>& along, Deskewed from, const Pose3& step, double step_s) const {
  const double unit = steps_per_unit(from, step_s);
  if (along.empty() || unit == 0) return false;
  const auto [earliest, latest] = std::minmax_element(along.begin(), along.end());
  const double span = (*latest - *earliest) * unit;  // the sweep, in steps
  return smear_m(step, span, scan_.max_range_m / 2) >= kLeastSmearM;
}

bool SweepDeskew::deskew_under(std::vector<float>& xyz, const std::vector<float>& along, Deskewed from,
                               const Pose3& step, double step_s) const {
  if (!smeared(along, from, step, step_s)) return false;
  deskew(xyz, along, step, steps_per_unit(from, step_s));
  return true;
}

}  // namespace esoc
