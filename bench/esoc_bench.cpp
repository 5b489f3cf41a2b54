// esoc-lam per scan: the whole pipeline and each stage (from the profiling
// events on PoCL, wall time on the reference), both engines and backends, on
// simulated RS-16 scans at 2, 5 and 10 m and the real BALM scans; sweeps over
// points per scan and map size for the hash engine.
#include <benchmark/benchmark.h>

#include <string>

#include "esoc_bench.hpp"
#include "fixtures.hpp"

namespace esoc::bench {
namespace {

void pipeline(benchmark::State& state, std::string engine, std::string backend, std::string data, double range) {
  const ScanSet& set = data == "balm" ? balm_scans() : simulated_scans();
  Stepper s(backend, params_for(engine, range));
  s.prefill(engine == "hash" ? 16384 : 0, set);
  run_steps(state, s, set);
}

void points_sweep(benchmark::State& state, std::string backend) {
  const auto n = static_cast<std::size_t>(state.range(0));
  ScanSet set;
  for (std::uint64_t k = 0; k < kPointsSweepScans; ++k) {
    set.scans.push_back(ball_cloud(n, 5.0f, k + 1));
    Pose3 pose = Pose3::Identity();
    pose.translation() = Eigen::Vector3d(0.2 * k, 0, 0.4);
    set.poses.push_back(pose);
  }
  Stepper s(backend, params_for("hash", 5.0));
  run_steps(state, s, set);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void map_sweep(benchmark::State& state, std::string backend) {
  Stepper s(backend, params_for("hash", 5.0));
  s.prefill(static_cast<std::size_t>(state.range(0)), simulated_scans());
  run_steps(state, s, simulated_scans());
}

}  // namespace

void register_pipeline_benchmarks() {
  for (const char* backend : {"reference", "opencl"}) {
    for (const char* engine : {"paper", "hash"}) {
      for (const double range : {2.0, 5.0, 10.0}) {
        const std::string name = std::string("pipeline/") + engine + "/" + backend + "/sim_" +
                                 std::to_string(static_cast<int>(range)) + "m";
        benchmark::RegisterBenchmark(name.c_str(), pipeline, engine, backend, "sim", range)
            ->Unit(benchmark::kMillisecond);
      }
      // The BALM scans of tests/data are cropped to 5.1 m: 5 m is their largest range.
      const std::string balm = std::string("pipeline/") + engine + "/" + backend + "/balm_5m";
      benchmark::RegisterBenchmark(balm.c_str(), pipeline, engine, backend, "balm", 5.0)
          ->Unit(benchmark::kMillisecond);
    }
    // Each repetition is the scans once on an empty map, the same work on
    // every backend: cycling through them, a scan's cost fell as its voxels
    // and planes were there already, so the mean depended on how many
    // iterations the library chose for the backend's speed.
    benchmark::RegisterBenchmark((std::string("points/hash/") + backend).c_str(), points_sweep, backend)
        ->RangeMultiplier(2)
        ->Range(1 << 10, 1 << 17)
        ->Iterations(kPointsSweepScans)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("map/hash/") + backend).c_str(), map_sweep, backend)
        ->Arg(1 << 10)
        ->Arg(1 << 14)
        ->Arg(1 << 17)
        ->Arg(1 << 20)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace esoc::bench
