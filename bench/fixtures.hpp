// What the benchmarks run on: simulated RS-16 scans along the demo loop, the
// real BALM scans, synthetic clouds, and a step of either engine without the
// gate (every step does the work of an integrated scan).
#pragma once

#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/map_engine.hpp"
#include "core/registration/registrar.hpp"
#include "core/pose.hpp"

namespace esoc::bench {

struct ScanSet {
  std::vector<std::vector<float>> scans;  // packed xyz, LiDAR frame
  std::vector<Pose3> poses;
};

// `count` RS-16 scans (28,800 rays) 0.125 m apart along the simulated loop.
const ScanSet& simulated_scans(std::size_t count = 40);
// The 24 BALM scans of tests/data (cropped to 5.1 m) with their poses.
const ScanSet& balm_scans();
// n points uniform in a ball of `radius` metres around the sensor.
std::vector<float> ball_cloud(std::size_t n, float radius, std::uint64_t seed);

Params params_for(const std::string& engine, double range);

// Scan-to-map registration cases on the simulated loop (2 cm range noise,
// 5 m, 6-DoF): a local map of every 10th scan at its true pose, and query
// scans between those, each with a prior off its true pose by a seeded error
// (normal, sigma 3 cm in x and y, 1 cm in z, 1.5 degrees of yaw, 0.3 of roll
// and pitch: off in all six directions, as a hand-held sensor's prior is; a
// ground robot's odometry on a flat floor errs in x, y and yaw alone).
struct RegistrationCases {
  Params params;
  ScanSet map_scans, queries;  // queries.poses are the true poses
  std::vector<Pose3> priors;
};
const RegistrationCases& registration_cases();

// One backend stepping through scans like the pipeline does on integrated
// scans, for the engine in its params.
class Stepper {
 public:
  Stepper(const std::string& backend, const Params& params);
  // Runs one scan at `pose` and waits; device (or stage) times land in times().
  void step(const std::vector<float>& xyz, const Pose3& pose);
  // Fills the map to at least `voxels` points: the paper engine by stepping
  // through `warmup`, the hash engine with synthetic voxels 50 m away.
  void prefill(std::size_t voxels, const ScanSet& warmup);
  // Aligns a scan to the map from `prior` (the map unchanged).
  RegistrationResult align(const std::vector<float>& xyz, const Pose3& prior);
  // Aligns, then runs the scan at the registered pose, as the pipeline does.
  RegistrationResult step_registered(const std::vector<float>& xyz, const Pose3& prior);
  std::vector<float> map() { return engine_->map(Frame::World, last_pose_); }
  std::uint32_t map_size() const { return counters_[ESOC_C_MAP_SIZE]; }
  const StageTimes& times() const { return times_; }
  const Counters& counters() const { return counters_; }
  std::string describe() const { return engine_->describe(); }

 private:
  Params params_;
  std::unique_ptr<MapEngine> engine_;
  std::unique_ptr<Registrar> registrar_;  // the hash engine's with registration on
  Pose3 last_pose_ = Pose3::Identity();
  bool started_ = false;
  Counters counters_{};
  StageTimes times_{};
};

// The benchmark's iterations: `step(i)` on `s` for scan i = 0, 1, ...,
// cycling through `scans`. Host wall time per scan is the benchmark's time;
// the per-stage device times (milliseconds, averaged) and the map size ride
// along as counters.
void run_steps(benchmark::State& state, Stepper& s, std::size_t scans, const std::function<void(std::size_t)>& step);
// Steps through `set` at its poses.
void run_steps(benchmark::State& state, Stepper& s, const ScanSet& set);

}  // namespace esoc::bench
