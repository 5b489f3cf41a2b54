// What the registration tests share: their parameters, poses moved by known
// offsets, simulated scans, a map with a registrar on it, the realistic
// loop, and the street.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/hash_engine.hpp"
#include "core/params.hpp"
#include "core/registration/registrar.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace esoc::test {

// The hash engine at 5 m with registration in `mode`.
Params reg_params(Registration mode = Registration::SixDof);

// The world-frame offset registration corrects: translation, then yaw,
// pitch and roll about the sensor's position.
Pose3 moved(const Pose3& pose, double dx, double dy, double dz, double yaw_deg, double pitch_deg = 0,
            double roll_deg = 0);

// An RS-16 scan of `world` from `pose`, with `noise` (m) of range noise.
std::vector<float> scan_at(const sim::World& world, const Pose3& pose, std::uint64_t seed, double noise = 0);

// The first pose of the simulated loop round the table.
Pose3 start();

// A hash engine's map and a registrar on it.
struct Mapped {
  Mapped(const std::string& backend, const Params& params);
  // Registers `scan` to the map from `prior`, the map unchanged.
  RegistrationResult align(const std::vector<float>& scan, const Pose3& prior,
                           PriorSource source = PriorSource::Odometry);
  HashBackend& backend() { return engine->backend(); }
  std::vector<float> map() { return engine->map(Frame::World, Pose3::Identity()); }

  std::unique_ptr<HashEngine> engine;
  Registrar registrar;
};
// A map holding the scans of `world` taken at `poses`.
std::unique_ptr<Mapped> mapped(const std::string& backend, const Params& p, const sim::World& world,
                               const std::vector<Pose3>& poses);

::testing::AssertionResult same_pose_bits(const Pose3& a, const Pose3& b);
double angle_deg(const Pose3& a, const Pose3& b);

// The simulated loop with TurtleBot-like odometry (esoc-lam simulate --realistic).
struct RealisticLoop {
  RealisticLoop();
  // The map's error share and the run's trajectory, mapped from `poses` (or none).
  std::pair<double, std::vector<Pose3>> map(const Params& p, const std::vector<Pose3>* poses) const;

  sim::World world;
  std::vector<Pose3> truth, odometry;
  std::vector<std::vector<float>> scans;
};

// The street as the command line maps it at 30 m: the voxels it takes there
// (range / 100) and the road kept (--floor -100).
Params street_params();
// The first `n` scans of the drive down street 1, with 2 cm range noise.
std::vector<std::vector<float>> street_scans(sim::Lidar sensor, std::size_t n, bool traffic);

}  // namespace esoc::test
