#include "fixtures.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/hash_engine.hpp"
#include "opencl/backend_factory.hpp"
#include "core/param_table.hpp"
#include "sim/lidar.hpp"
#include "io/sequence.hpp"
#include "sim/trajectory.hpp"

namespace esoc::bench {

const ScanSet& simulated_scans(std::size_t count) {
  static ScanSet set = [count] {
    ScanSet s;
    const sim::World world = sim::furnished_room(1);
    const std::vector<Pose3> loop = sim::loop_around_table(sim::Drive{});
    std::mt19937_64 rng(1);
    sim::Lidar sensor;
    sensor.range_noise_m = 0.01;
    for (std::size_t i = 0; i < count; ++i) {
      const Pose3& pose = loop[(5 * i) % loop.size()];
      s.poses.push_back(pose);
      s.scans.push_back(sim::scan(world, pose, sensor, rng));
    }
    return s;
  }();
  return set;
}

const ScanSet& balm_scans() {
  static ScanSet set = [] {
    ScanSet s;
    const Sequence seq = Sequence::open(std::string(ESOC_TEST_DATA) + "/balm_indoor_5m");
    for (std::size_t i = 0; i < seq.size(); ++i) {
      s.scans.push_back(seq.load(i));
      s.poses.push_back(seq.scan(i).pose);
    }
    return s;
  }();
  return set;
}

std::vector<float> ball_cloud(std::size_t n, float radius, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-radius, radius);
  std::vector<float> xyz;
  xyz.reserve(3 * n);
  while (xyz.size() < 3 * n) {
    const float x = u(rng), y = u(rng), z = u(rng) * 0.3f;
    if (x * x + y * y + z * z <= radius * radius) xyz.insert(xyz.end(), {x, y, z});
  }
  return xyz;
}

Params params_for(const std::string& engine, double range) {
  return resolve_params({{"engine", engine}, {"range", exact_text(range)}});
}

const RegistrationCases& registration_cases() {
  static RegistrationCases cases = [] {
    RegistrationCases c;
    c.params = params_for("hash", 5.0);
    c.params.registration.mode = Registration::SixDof;
    const sim::World world = sim::furnished_room(1);
    const std::vector<Pose3> loop = sim::loop_around_table(sim::Drive{});
    std::mt19937_64 rng(7);
    sim::Lidar sensor;
    sensor.range_noise_m = 0.02;
    std::normal_distribution<double> unit(0.0, 1.0);
    const double deg = M_PI / 180;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      ScanSet& into = i % 10 == 0 ? c.map_scans : c.queries;
      if (i % 10 != 0 && i % 10 != 5) continue;
      into.poses.push_back(loop[i]);
      into.scans.push_back(sim::scan(world, loop[i], sensor, rng));
      if (i % 10 != 5) continue;
      const double e[6] = {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)};  // drawn in order
      Pose3 prior = loop[i];
      prior.linear() = rotation_rpy(0.3 * deg * e[2], 0.3 * deg * e[1], 1.5 * deg * e[0]) * loop[i].linear();
      prior.translation() += Eigen::Vector3d(0.03 * e[3], 0.03 * e[4], 0.01 * e[5]);
      c.priors.push_back(prior);
    }
    return c;
  }();
  return cases;
}

Stepper::Stepper(const std::string& backend, const Params& params)
    : params_(params), engine_(make_engine(backend, params)) {
  if (params.engine == Engine::Hash && params.registration.mode != Registration::Off)
    registrar_ = std::make_unique<Registrar>(params, static_cast<HashEngine&>(*engine_), hash_backend_maker(backend));
  times_.fill(-1.0);
}

RegistrationResult Stepper::align(const std::vector<float>& xyz, const Pose3& prior) {
  if (!registrar_) {
    RegistrationResult r;
    r.pose = prior;
    return r;
  }
  return registrar_->register_scan(xyz, Prior{prior, PriorSource::Odometry, false});
}

void Stepper::step(const std::vector<float>& xyz, const Pose3& pose) {
  const ScanPose at{pose, last_pose_, planar(pose), planar(last_pose_)};
  engine_->run(started_ ? Outcome::Integrated : Outcome::Init, xyz, at);
  counters_ = engine_->finish(&times_);
  last_pose_ = pose;
  started_ = true;
}

RegistrationResult Stepper::step_registered(const std::vector<float>& xyz, const Pose3& prior) {
  const RegistrationResult r = align(xyz, prior);
  step(xyz, r.pose);
  return r;
}

void Stepper::prefill(std::size_t voxels, const ScanSet& warmup) {
  if (params_.engine == Engine::Paper) {
    for (std::size_t i = 0; i < warmup.scans.size(); ++i) step(warmup.scans[i], warmup.poses[i]);
    return;
  }
  // Grids of cell centres one voxel apart, in scope and above the floor cut,
  // seen from poses 100 m and more from the loop: one new voxel per centre,
  // each repeated to the minimum points a voxel needs.
  const double leaf = params_.hash.leaf_m, half = 0.95 * params_.scan.max_range_m / std::sqrt(3.0);
  const int side = static_cast<int>(2 * half / leaf), height = static_cast<int>(half / leaf);
  const std::size_t repeat = params_.hash.min_points, max_cells = params_.scan.input_capacity / repeat;
  for (int chunk = 0; map_size() < voxels; ++chunk) {
    std::vector<float> grid;
    std::size_t cells = 0;
    for (int i = 0; i < side && cells < max_cells; ++i)
      for (int j = 0; j < side && cells < max_cells; ++j)
        for (int k = 0; k < height && cells < max_cells && cells + map_size() < voxels; ++k, ++cells)
          for (std::size_t r = 0; r < repeat; ++r)
            grid.insert(grid.end(), {static_cast<float>(-half + (i + 0.5) * leaf),
                                     static_cast<float>(-half + (j + 0.5) * leaf), static_cast<float>((k + 0.5) * leaf)});
    Pose3 far = Pose3::Identity();
    far.translation() = Eigen::Vector3d(100.0 + 20.0 * chunk, 0.0, 0.0);
    const std::size_t before = map_size();
    engine_->run(Outcome::Integrated, grid, ScanPose{far, far, planar(far), planar(far)});
    counters_ = engine_->finish(nullptr);
    if (map_size() == before) throw std::runtime_error("map prefill: a chunk of cells added no voxel");
  }
}

void run_steps(benchmark::State& state, Stepper& s, std::size_t scans, const std::function<void(std::size_t)>& step) {
  std::vector<double> sums(kStageCount, 0.0);
  std::size_t i = 0, steps = 0;
  for (auto _ : state) {
    step(i);
    for (int k = 0; k < kStageCount; ++k)
      if (s.times()[k] > 0) sums[k] += s.times()[k];
    i = (i + 1) % scans;
    ++steps;
  }
  for (int k = 0; k < kStageCount; ++k)
    if (sums[k] > 0) state.counters[stage_name(static_cast<Stage>(k))] = sums[k] / steps;
  state.counters["map_points"] = s.map_size();
  state.SetLabel(s.describe());
}

void run_steps(benchmark::State& state, Stepper& s, const ScanSet& set) {
  run_steps(state, s, set.scans.size(), [&](std::size_t i) { s.step(set.scans[i], set.poses[i]); });
}

}  // namespace esoc::bench
