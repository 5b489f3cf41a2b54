#include "support/registration.hpp"

#include <cstring>
#include <random>

#include "core/param_table.hpp"
#include "eval/quality.hpp"
#include "opencl/backend_factory.hpp"
#include "sim/odometry.hpp"
#include "sim/street.hpp"
#include "sim/trajectory.hpp"
#include "support/support.hpp"

namespace esoc::test {

Params reg_params(Registration mode) {
  Params p = resolve_params({{"engine", "hash"}, {"range", "5"}});
  p.scan.map_capacity = 1 << 16;
  p.registration.mode = mode;
  return p;
}

Pose3 moved(const Pose3& pose, double dx, double dy, double dz, double yaw_deg, double pitch_deg, double roll_deg) {
  const double k = M_PI / 180;
  Pose3 out = pose;
  out.linear() = rotation_rpy(roll_deg * k, pitch_deg * k, yaw_deg * k) * pose.linear();
  out.translation() += Eigen::Vector3d(dx, dy, dz);
  return out;
}

std::vector<float> scan_at(const sim::World& world, const Pose3& pose, std::uint64_t seed, double noise) {
  std::mt19937_64 rng(seed);
  sim::Lidar sensor;
  sensor.range_noise_m = noise;
  return sim::scan(world, pose, sensor, rng);
}

Pose3 start() { return sim::loop_around_table(sim::Drive{}).front(); }

Mapped::Mapped(const std::string& backend, const Params& params)
    : engine(std::make_unique<HashEngine>(make_hash(backend, params))),
      registrar(params, *engine, hash_backend_maker(backend)) {}

RegistrationResult Mapped::align(const std::vector<float>& scan, const Pose3& prior, PriorSource source) {
  return registrar.register_scan(scan, Prior{prior, source, false});
}

std::unique_ptr<Mapped> mapped(const std::string& backend, const Params& p, const sim::World& world,
                               const std::vector<Pose3>& poses) {
  auto m = std::make_unique<Mapped>(backend, p);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const ScanPose at{poses[i], poses[i], planar(poses[i]), planar(poses[i])};
    const std::vector<float> scan = scan_at(world, poses[i], 100 + i);  // read until finish()
    m->engine->run(i == 0 ? Outcome::Init : Outcome::Integrated, scan, at);
    m->engine->finish(nullptr);
  }
  return m;
}

::testing::AssertionResult same_pose_bits(const Pose3& a, const Pose3& b) {
  if (std::memcmp(a.matrix().data(), b.matrix().data(), sizeof(double) * 16) == 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n" << a.matrix() << "\n!=\n" << b.matrix();
}

double angle_deg(const Pose3& a, const Pose3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI;
}

RealisticLoop::RealisticLoop() : world(sim::furnished_room(1)), truth(sim::loop_around_table(sim::Drive{})) {
  odometry = sim::dead_reckon(truth, {0.02, 0.01, 0.002, 0.1}, 1);
  std::mt19937_64 rng(1);
  sim::Lidar sensor;
  sensor.range_noise_m = 0.02;
  for (const auto& pose : truth) scans.push_back(sim::scan(world, pose, sensor, rng));
}

std::pair<double, std::vector<Pose3>> RealisticLoop::map(const Params& p, const std::vector<Pose3>* poses) const {
  Pipeline pipeline = pipeline_on("reference", p);
  std::vector<Pose3> used;
  for (std::size_t i = 0; i < scans.size(); ++i)
    used.push_back(pipeline.process(i, scans[i], poses ? std::optional<Pose3>((*poses)[i]) : std::nullopt).pose);
  // Without poses the map is in the first scan's frame.
  const std::vector<float> m =
      poses ? pipeline.map(Frame::World) : transform_points(pipeline.map(Frame::World), truth.front());
  // Only the error against the world model is judged here; the map stands
  // in for the observed surface, which the coverage (not used) needs.
  const eval::SurfaceDistance surface = [this](const Eigen::Vector3d& q) { return sim::surface_distance(world, q); };
  return {eval::assess(m, surface, m, {}).error_share, used};
}

Params street_params() { return resolve_params({{"engine", "hash"}, {"range", "30"}, {"floor", "-100"}}); }

std::vector<std::vector<float>> street_scans(sim::Lidar sensor, std::size_t n, bool traffic) {
  sensor.range_noise_m = 0.02;
  const std::vector<Pose3> drive = sim::drive_down_street();
  const sim::World street = sim::street(1);
  std::mt19937_64 rng(1);
  std::vector<std::vector<float>> scans;
  for (std::size_t i = 0; i < n; ++i)
    scans.push_back(sim::scan(traffic ? sim::with_traffic(street, drive, i) : street, drive[i], sensor, rng));
  return scans;
}

}  // namespace esoc::test
