// A car on the simulated street from its 64-beam scans alone, mapped as
// docs/registration.md maps it (--range 30 --floor -100, the 0.3 m voxels
// the command line takes at 30 m): the time per scan over the whole drive,
// first scans included, and the drive's trajectory error. The real street
// recordings (KISS-ICP's bar) are not on this machine; this stands in.
#include <chrono>
#include <memory>
#include <optional>
#include <random>

#include "backend_factory.hpp"
#include "esoc_bench.hpp"
#include "fixtures.hpp"
#include "lidar.hpp"
#include "pipeline.hpp"
#include "street.hpp"
#include "trajectory_error.hpp"

namespace esoc::bench {
namespace {

struct Street {
  Params params;
  ScanSet drive;  // the true poses
};

const Street& street() {
  static Street s = [] {
    Street out;
    out.params = params_for("hash", 30.0);
    out.params.hash_leaf_m = default_hash_leaf_m(30.0);
    out.params.floor_z_m = -100;
    const sim::World world = sim::street(1);
    sim::Lidar sensor = sim::sixty_four_beams();
    sensor.range_noise_m = 0.02;
    std::mt19937_64 rng(1);
    for (const Pose3& pose : sim::drive_down_street()) {
      out.drive.poses.push_back(pose);
      out.drive.scans.push_back(sim::scan(world, pose, sensor, rng));
    }
    return out;
  }();
  return s;
}

std::unique_ptr<Pipeline> fresh_pipeline(const std::string& backend) {
  return std::make_unique<Pipeline>(street().params, make_engine(backend, street().params));
}

// One iteration is the whole drive on a new map; its time is the drive's
// mean per scan.
void scans_alone(benchmark::State& state, std::string backend) {
  const Street& s = street();
  const std::size_t n = s.drive.scans.size();
  std::vector<Pose3> used;
  for (auto _ : state) {
    const auto pipeline = fresh_pipeline(backend);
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
  for (const char* backend : {"reference", "opencl"})
    benchmark::RegisterBenchmark((std::string("scans_alone/street/") + backend).c_str(), scans_alone, backend)
        ->UseManualTime()
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace esoc::bench
