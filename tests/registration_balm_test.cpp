// BALM's real hand-held indoor scans (tests/data/balm_indoor_*) with a drift
// added to their poses: what registration holds, and what it recovers.
#include <cmath>
#include <cstdio>
#include <random>

#include "eval/trajectory_error.hpp"
#include "core/param_table.hpp"
#include "io/sequence.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// BALM's poses (bundle-adjusted: the truth here) with a drift added: every
// motion between consecutive scans gets a seeded error, its translation 3 %
// longer plus 1 cm (sigma) per axis, and a turn of 0.5 degrees (sigma) about
// z and 0.1 about x and y; the errors accumulate along the path.
std::vector<Pose3> drifted(const std::vector<Pose3>& truth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double k = M_PI / 180;
  std::vector<Pose3> out{truth.front()};
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose3 step = truth[i - 1].inverse() * truth[i];
    const double e[6] = {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)};  // drawn in order
    step.translation() = 1.03 * step.translation() + 0.01 * Eigen::Vector3d(e[0], e[1], e[2]);
    step.linear() = rotation_rpy(0.1 * k * e[5], 0.1 * k * e[4], 0.5 * k * e[3]) * step.linear();
    out.push_back(out.back() * step);
  }
  return out;
}

// A BALM folder's scans and poses, and the poses a pipeline uses on them
// from a prior.
struct Balm {
  explicit Balm(const std::string& folder) {
    const Sequence seq = Sequence::open(test_data(folder));
    for (std::size_t i = 0; i < seq.size(); ++i) {
      truth.push_back(seq.scan(i).pose);
      scans.push_back(seq.load(i));
    }
  }
  std::vector<ScanRecord> run(const Params& p, const std::vector<Pose3>& odometry) const {
    Pipeline pipeline = pipeline_on("reference", p);
    std::vector<ScanRecord> out;
    for (std::size_t i = 0; i < scans.size(); ++i) out.push_back(pipeline.process(i, scans[i], odometry[i]));
    return out;
  }
  std::vector<Pose3> truth;
  std::vector<std::vector<float>> scans;  // read by the engine until finish()
};

std::vector<Pose3> poses_of(const std::vector<ScanRecord>& records) {
  std::vector<Pose3> out;
  for (const ScanRecord& r : records) out.push_back(r.pose);
  return out;
}

// Within 5 m, BALM's scans see only the floor 1.5 m below the hand-held
// sensor (99 % of the points): height, roll and pitch are observable, x, y
// and yaw are not. Registration holds the latter at the prior, saying so,
// and lowers the height error; the map's floor, extended by each registered
// scan, drifts in tilt itself (nothing else fixes it), so neither height nor
// tilt come back to the truth (docs/registration.md has the figures).
TEST(Registration, BalmsFloorOnlyScansHoldXYAndYawAndLowerTheHeightError) {
  const Balm balm("balm_indoor_5m");
  auto height_rms = [&](const std::vector<Pose3>& poses) {
    double sum = 0;
    for (std::size_t i = 0; i < balm.truth.size(); ++i)
      sum += std::pow(poses[i].translation().z() - balm.truth[i].translation().z(), 2);
    return std::sqrt(sum / balm.truth.size());
  };
  Params p = reg_params();
  p.scan.floor_z_m = -100;  // the sensor's frame is not level: no floor cut
  // A hand-held sensor's odometry, as the drift added; at the ground robot's
  // bound, which holds x, y and yaw on every scan (at the hand-held one,
  // 0.005, two scans solve one of them from the floor's unevenness).
  p.registration.odometry_drift = OdometryDrift::SixDof;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Pose3> odometry = drifted(balm.truth, seed);
    const std::vector<ScanRecord> records = balm.run(p, odometry);
    for (std::size_t i = 1; i < records.size(); ++i) {
      EXPECT_EQ(records[i].registration.fallback, nullptr) << seed << " " << i;
      EXPECT_EQ(records[i].registration.held, 3u) << seed << " " << i;
    }
    EXPECT_LT(height_rms(poses_of(records)) * 1.2, height_rms(odometry)) << seed;
  }
}

// Within 15 m the hall's walls are in view, and the same drift is undone.
// x, y and yaw are then seen by the few of the 2048 registration points on
// walls, below the default bound on weakly seen directions (with it, 5.7 cm
// or more ATE is left): this hand-held sensor takes the lower bound. Prints
// the trajectory errors (docs/registration.md quotes them). Its odometry
// drifts in all six directions.
TEST(Registration, BalmsDriftedPosesAreRecoveredWithTheWallsInView) {
  const Balm balm("balm_indoor_15m");
  // As the command line maps it with these flags (the 5 m tests' voxel side).
  const Params p = resolve_params({{"engine", "hash"}, {"range", "15"}, {"leaf", "0.1"}, {"map-capacity", "1048576"},
                                   {"floor", "-100"}, {"odometry-drift", "6dof"}});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Pose3> odometry = drifted(balm.truth, seed);
    const std::vector<ScanRecord> records = balm.run(p, odometry);
    const eval::TrajectoryError with = eval::trajectory_error(poses_of(records), balm.truth);
    const eval::TrajectoryError without = eval::trajectory_error(odometry, balm.truth);
    std::printf("seed %d: ATE aligned %.4f m, from the first %.4f m, RPE per 1 m %.2f %%, %.3f deg/m "
                "(drifted: %.4f, %.4f m, %.2f %%, %.3f deg/m)\n",
                static_cast<int>(seed), with.ate_aligned_m, with.ate_first_m, with.relative[0].translation_pct,
                with.relative[0].rotation_deg_per_m, without.ate_aligned_m, without.ate_first_m,
                without.relative[0].translation_pct, without.relative[0].rotation_deg_per_m);
    EXPECT_LT(with.ate_aligned_m, 0.02) << seed;
    EXPECT_LT(with.ate_aligned_m * 3, without.ate_aligned_m) << seed;
    EXPECT_LT(with.relative[0].translation_pct * 2, without.relative[0].translation_pct) << seed;
    EXPECT_LT(with.relative[0].rotation_deg_per_m * 2, without.relative[0].rotation_deg_per_m) << seed;
  }
}

}  // namespace
}  // namespace esoc::test
