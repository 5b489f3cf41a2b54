// Scan-to-map registration, one scan at a time (docs/registration.md): the
// same systems and poses on both backends, what it recovers, and where it
// holds to the prior.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/lidar.hpp"
#include "sim/trajectory.hpp"
#include "core/registration/point_choice.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

TEST(Registration, SystemsAndPosesAreEqualOnBothBackends) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  const Params p = reg_params();
  auto ref = mapped("reference", p, world, {loop[0], loop[20]});
  auto cl = mapped("opencl", p, world, {loop[0], loop[20]});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-0.04, 0.04), a(-1.0, 1.0);
  for (int k = 0; k < 4; ++k) {
    const Pose3 truth = loop[5 + 4 * k];
    const std::vector<float> points = choose_registration_points(p.scan, p.registration.points, scan_at(world, truth, 200 + k, 0.02)).xyz;
    ref->backend().set_registration_points(points);
    cl->backend().set_registration_points(points);
    const Pose3 at = moved(truth, d(rng), d(rng), d(rng), a(rng), a(rng), a(rng));
    const RegistrationSystem s = ref->backend().registration_system(rigid_of(at), 0.01f, 0.0011f);
    EXPECT_GT(s[ESOC_REG_N], 500);
    EXPECT_EQ(s, cl->backend().registration_system(rigid_of(at), 0.01f, 0.0011f)) << "pose " << k;
    const std::vector<float> scan = scan_at(world, truth, 300 + k, 0.02);
    const RegistrationResult r = ref->align(scan, at), c = cl->align(scan, at);
    EXPECT_TRUE(same_pose_bits(r.pose, c.pose)) << "pose " << k;
    EXPECT_EQ(r.iterations, c.iterations);
    EXPECT_EQ(r.correspondences, c.correspondences);
  }
  EXPECT_TRUE(same_bits(ref->map(), cl->map()));
}

TEST(Registration, AKnownOffsetBetweenTwoScansIsRecovered) {
  // A sensor pitched 30 degrees and rolled 15, the floor in the map (no floor
  // cut): floor, walls and ceiling fix all six directions.
  const sim::World world = sim::furnished_room(3);
  Params p = reg_params();
  p.scan.floor_z_m = -5;
  p.registration.iterations = 30;
  const Pose3 a = moved(start(), 0, 0, 0, 0, 30, 15), b = moved(a, 0.10, 0.02, 0, 3);
  auto engine = mapped("reference", p, world, {a});
  const Pose3 prior = moved(b, 0.03, -0.02, 0.01, 0.5, 0.2, -0.2);
  const RegistrationResult r = engine->align(scan_at(world, b, 9), prior);
  EXPECT_EQ(r.fallback, nullptr);
  EXPECT_LT((r.pose.translation() - b.translation()).norm(), 0.001) << r.pose.translation().transpose();
  EXPECT_LT(angle_deg(r.pose, b), 0.01);
  EXPECT_GT(r.correction_m, 0.03);
}

// The reported residual is the weighted RMS of the point-to-plane distances:
// a scan with 2 cm range noise, registered to a noise-free map of the same
// place, has residuals of about that noise times the cosine of incidence.
TEST(Registration, TheResidualIsThePointToPlaneSpreadOfTheScansNoise) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  const Params p = reg_params();
  auto engine = mapped("reference", p, world, {loop[0], loop[10]});
  for (const double noise : {0.01, 0.02}) {
    const RegistrationResult r = engine->align(scan_at(world, loop[5], 11, noise), moved(loop[5], 0.02, 0, 0, 0.5));
    EXPECT_EQ(r.fallback, nullptr);
    EXPECT_GT(r.residual_m, 0.3 * noise) << noise;
    EXPECT_LT(r.residual_m, 1.0 * noise) << noise;
  }
}

TEST(Registration, AnEmptyMapFallsBackToThePrior) {
  const Params p = reg_params();
  Mapped engine("reference", p);
  const Pose3 prior = moved(start(), 0.1, 0, 0, 2);
  const RegistrationResult r = engine.align(scan_at(sim::furnished_room(1), start(), 1), prior);
  EXPECT_STREQ(r.fallback, "empty map");
  EXPECT_TRUE(same_pose_bits(r.pose, prior));
}

TEST(Registration, ACorridorHoldsItsLengthAtThePriorAndSaysSo) {
  // Two walls 2 m apart, 40 m long; the floor is cut and the ceiling out of
  // view: nothing fixes the position along the corridor, or the height.
  sim::World corridor;
  corridor.room = Eigen::Vector3d(40, 2, 2.5);
  Pose3 truth = Pose3::Identity();
  truth.translation() = Eigen::Vector3d(20, 1, 0.4);
  const Params p = reg_params();
  auto engine = mapped("reference", p, corridor, {truth});
  const Pose3 prior = moved(truth, 0.05, 0.03, 0, 1.0);
  const RegistrationResult r = engine->align(scan_at(corridor, truth, 4), prior);
  EXPECT_GE(r.held, 1u);
  EXPECT_NEAR(r.pose.translation().x(), prior.translation().x(), 1e-3);  // held, not jumped
  EXPECT_NEAR(r.pose.translation().y(), truth.translation().y(), 2e-3);  // across: corrected
  EXPECT_LT(angle_deg(r.pose, truth), 0.1);  // of the prior's 1 degree
}

TEST(Registration, AScanOfSomewhereElseFallsBackToThePrior) {
  // The map is of the room; the scan is of a corridor.
  const Params p = reg_params();
  auto engine = mapped("reference", p, sim::furnished_room(1), {start()});
  sim::World corridor;
  corridor.room = Eigen::Vector3d(40, 2, 2.5);
  const RegistrationResult r = engine->align(scan_at(corridor, moved(start(), 15, -0.5, 0, 0), 5), start());
  EXPECT_NE(r.fallback, nullptr);
  EXPECT_TRUE(same_pose_bits(r.pose, start()));
}

TEST(Registration, PlanarModeLeavesHeightRollAndPitchUntouched) {
  const sim::World world = sim::furnished_room(2);
  const Params p = reg_params(Registration::Planar);
  const Pose3 a = start(), b = moved(a, 0.05, 0, 0, 1);
  auto engine = mapped("reference", p, world, {a});
  const Pose3 prior = moved(b, 0.02, 0.02, 0.01, 0.5, 0.3, 0.3);
  const RegistrationResult r = engine->align(scan_at(world, b, 6), prior);
  EXPECT_EQ(r.fallback, nullptr);
  EXPECT_EQ(r.pose.translation().z(), prior.translation().z());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(r.pose.linear()(2, c), prior.linear()(2, c)) << c;
  EXPECT_LT((r.pose.translation().head<2>() - b.translation().head<2>()).norm(), 0.01);
}

// The angle between two poses' up axes: their difference in roll and pitch.
double tilt_error_deg(const Pose3& a, const Pose3& b) {
  const double c = a.linear().col(2).dot(b.linear().col(2));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
}

// At 5 m with the floor cut, height, roll and pitch are seen only by the
// walls' height spread and box tops (below the bound): with planar drift
// the odometry's tilt is weighed against what the scan sees, and an
// odometry tilted 0.4 degrees in roll and pitch is corrected by at least a
// fifth (from this one scan; the prior counts for more at 0.1 degrees);
// with no error allowed for it (0) it is held. The same poses on both
// backends.
TEST(Registration, AWeaklySeenTiltIsWeighedAgainstTheOdometrysErrorNotHeld) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  Params p = reg_params();
  const Pose3 truth = loop[5], prior = moved(truth, 0.02, -0.01, 0.005, 0.5, 0.4, -0.4);
  const std::vector<float> scan = scan_at(world, truth, 12, 0.02);
  auto ref = mapped("reference", p, world, {loop[0], loop[10]});
  auto cl = mapped("opencl", p, world, {loop[0], loop[10]});
  const RegistrationResult r = ref->align(scan, prior), c = cl->align(scan, prior);
  EXPECT_TRUE(same_pose_bits(r.pose, c.pose));
  ASSERT_EQ(r.fallback, nullptr);
  EXPECT_GE(r.weighed, 1u);
  const double before = tilt_error_deg(prior, truth), after = tilt_error_deg(r.pose, truth);
  std::printf("tilt error weighed: %.3f -> %.3f degrees (%u directions weighed)\n", before, after, r.weighed);
  EXPECT_LT(after, 0.8 * before);

  p.registration.odometry_tilt_error_deg = 0;
  const RegistrationResult held = mapped("reference", p, world, {loop[0], loop[10]})->align(scan, prior);
  ASSERT_EQ(held.fallback, nullptr);
  EXPECT_EQ(held.weighed, 0u);
  EXPECT_GE(held.held, 1u);
  // The held directions are mostly, not only, of height, roll and pitch.
  EXPECT_NEAR(tilt_error_deg(held.pose, Pose3::Identity()), tilt_error_deg(prior, Pose3::Identity()), 0.005);
  std::printf("tilt error held: %.3f degrees\n", tilt_error_deg(held.pose, truth));
}

}  // namespace
}  // namespace esoc::test
