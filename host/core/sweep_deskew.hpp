// A run's scans prepared and taken out of their sweeps (docs/deskew.md):
// each point's place in its sweep from the cloud's own times or the azimuth
// order, the points moved under the step since the last scan, and the
// first scans, mapped before any motion was known, kept to map again.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "core/gate.hpp"
#include "core/map_engine.hpp"
#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/sensor_crop.hpp"

namespace esoc {

// Where a scan's motion within its sweep was taken out from.
enum class Deskewed { No, Times, Azimuth };
const char* deskewed_name(Deskewed d);

class SweepDeskew {
 public:
  explicit SweepDeskew(const ScanParams& scan);

  // The scan with the elevation correction applied, the blind zone and the
  // platform's body dropped (the drops in `crop`), and deskewed under
  // `step` (last_T_this) over `step_s` seconds (how, in `deskewed`): a copy
  // held here, or `raw` itself when none of them applies. `point_times`:
  // each point's time from the scan's (s), when the cloud carries them.
  const std::vector<float>& prepare(const std::vector<float>& raw, const std::vector<float>* point_times,
                                    const std::optional<Pose3>& step, double step_s, CropCounts* crop,
                                    Deskewed* deskewed);

  // While no motion is known: the scan last prepared, mapped at `at`, is
  // kept to map again (at most a few; then they stay as they were taken).
  bool seeding() const { return seeding_; }
  void keep_last(const ScanPose& at);
  // The first motion known: the kept scans mapped again deskewed under it
  // into `engine`, restarted, when any is smeared and the engine can
  // start again; the map's size then. Seeding ends either way.
  std::optional<std::uint32_t> remap(MapEngine& engine, const Pose3& step, double step_s);

 private:
  struct Kept {
    std::vector<float> xyz, along;
    Deskewed from = Deskewed::No;  // what `along` holds; No: it cannot be deskewed
    ScanPose at;
  };

  // How many steps of `step_s` one unit of `along` (of kind `from`) is; 0:
  // not deskewed so.
  double steps_per_unit(Deskewed from, double step_s) const;
  // Whether a sweep of azimuth phases moving by `step` could be smeared
  // past the noise: tested before the phases are worked out.
  bool azimuth_smears(const Pose3& step, double step_s) const;
  // Whether points at `along` moving by `step` are smeared past the noise.
  bool smeared(const std::vector<float>& along, Deskewed from, const Pose3& step, double step_s) const;
  // Deskews `xyz`; false when it is not smeared and is left as it is.
  bool deskew_under(std::vector<float>& xyz, const std::vector<float>& along, Deskewed from, const Pose3& step,
                    double step_s) const;

  ScanParams scan_;
  std::vector<float> prepared_, along_;
  Deskewed along_from_ = Deskewed::No;
  // The shortest step between scans seen: the sweep time where it is below
  // a 10 Hz sensor's.
  double sweep_s_ = std::numeric_limits<double>::infinity();
  bool seeding_;
  std::vector<Kept> kept_;
};

}  // namespace esoc
