// A car on the simulated street from its 64-beam scans alone, mapped as
// docs/registration.md maps it (--range 30 --floor -100, the 0.3 m voxels
// the command line takes at 30 m): the time per scan over the whole drive,
// first scans included, and the drive's trajectory error. The real street
// recordings (KISS-ICP's bar) are not on this machine; this stands in. Its
// second form is the street seen by a LiDAR with KITTI's elevation error
// (0.205 degrees), mapped with --elevation-correction 0.205: what the
// correction costs a scan.
#include <chrono>
#include <memory>
#include <optional>
#include <random>

#include "opencl/backend_factory.hpp"
#include "esoc_bench.hpp"
#include "fixtures.hpp"
#include "sim/lidar.hpp"
#include "core/param_table.hpp"
#include "core/pipeline.hpp"
#include "sim/street.hpp"
#include "eval/trajectory_error.hpp"

namespace esoc::bench {
namespace {

struct Street {
  Params params;
  ScanSet drive;  // the true poses
};

constexpr double kKittiElevationError = 0.205;  // degrees

Street make_street(double elevation_error_deg) {
  Street out;
  out.params = resolve_params({{"engine", "hash"}, {"range", "30"}, {"floor", "-100"}});
  out.params.scan.elevation_correction_deg = elevation_error_deg;
  const sim::World world = sim::street(1);
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.range_noise_m = 0.02;
  sensor.elevation_error_deg = elevation_error_deg;
  std::mt19937_64 rng(1);
  for (const Pose3& pose : sim::drive_down_street()) {
    out.drive.poses.push_back(pose);
    out.drive.scans.push_back(sim::scan(world, pose, sensor, rng));
  }
  return out;
}

const Street& street(bool elevation_error) {
  if (elevation_error) {
    static const Street s = make_street(kKittiElevationError);
    return s;
  }
  static const Street s = make_street(0.0);
  return s;
}

// One iteration is the whole drive on a new map; its time is the drive's
// mean per scan.
void scans_alone(benchmark::State& state, std::string backend, bool elevation_error) {
  const Street& s = street(elevation_error);
  const std::size_t n = s.drive.scans.size();
  std::vector<Pose3> used;
  for (auto _ : state) {
    const auto pipeline = std::make_unique<Pipeline>(make_pipeline(backend, s.params));
    used.clear();
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) used.push_back(pipeline->process(i, s.drive.scans[i], std::nullopt).pose);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n);
  }
  const eval::TrajectoryError t = eval::trajectory_error(used, s.drive.poses);
  state.counters["ate_aligned_m"] = t.ate_aligned_m;
  state.counters["rpe_10m_pct"] = t.relative[1].translation_pct;
  state.counters["path_m"] = t.path_m;
}

}  // namespace

void register_street_benchmarks() {
  for (const bool elevation_error : {false, true})
    for (const char* backend : {"reference", "opencl"}) {
      const std::string name =
          std::string("scans_alone/") + (elevation_error ? "street_elevation_corrected/" : "street/") + backend;
      benchmark::RegisterBenchmark(name.c_str(), scans_alone, backend, elevation_error)
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace esoc::bench
