// The prior registration starts from: odometry counted from the last
// keyframe, a jump restarting that count, what of the keyframe's correction
// carries on, and constant velocity from the last two scans when there is
// no odometry.
#include <cmath>
#include <limits>

#include "core/registration/motion_prior.hpp"
#include "core/registration/search_distance.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

Pose3 at(double x, double y, double yaw) { return planar_pose(x, y, yaw); }

::testing::AssertionResult near(const Pose3& a, const Pose3& b) {
  if (a.isApprox(b, 1e-12)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n" << a.matrix() << "\n!=\n" << b.matrix();
}

// A jump bound of 1 m and `drift`.
RegistrationParams prior_params(OdometryDrift drift) {
  RegistrationParams p;
  p.odometry_jump_m = 1.0;
  p.odometry_drift = drift;
  return p;
}

TEST(MotionPrior, OdometryIsCountedFromTheLastKeyframe) {
  MotionPrior prior(prior_params(OdometryDrift::Planar));
  const Pose3 keyframe = at(1.00, 0.02, 0.1);  // registered a little off its odometry
  prior.update(keyframe, at(1, 0, 0.1), true);
  // A skipped scan whose registration moved it 3 cm: not carried on.
  prior.update(at(1.13, 0.0, 0.12), at(1.1, 0, 0.1), false);
  const Pose3 odometry = at(1.2, 0, 0.1);
  const Prior p = prior.predict(odometry);
  EXPECT_TRUE(near(p.pose, keyframe * (at(1, 0, 0.1).inverse() * odometry)));
  EXPECT_EQ(p.source, PriorSource::Odometry);
  // A keyframe moves the count on.
  const Pose3 next = at(1.21, 0.01, 0.1);
  prior.update(next, odometry, true);
  EXPECT_TRUE(near(prior.predict(at(1.3, 0, 0.1)).pose, next * (odometry.inverse() * at(1.3, 0, 0.1))));
}

TEST(MotionPrior, AnOdometryJumpRestartsTheCountFromThatScan) {
  MotionPrior prior(prior_params(OdometryDrift::Planar));
  prior.update(at(0, 0, 0), at(0, 0, 0), true);
  prior.update(at(0.1, 0, 0), at(0.1, 0, 0), true);
  const Pose3 reset = at(10, 0, 0);  // the odometry starts over elsewhere
  const Prior jump = prior.predict(reset);
  EXPECT_TRUE(near(jump.pose, at(0.2, 0, 0)));  // the last motion again
  EXPECT_TRUE(jump.odometry_jump);
  EXPECT_EQ(jump.source, PriorSource::Motion);
  const Pose3 registered = at(0.19, 0, 0);
  prior.update(registered, reset, false);  // skipped, yet the count starts here
  const Prior after = prior.predict(at(10.1, 0, 0));
  EXPECT_TRUE(near(after.pose, registered * at(0.1, 0, 0)));
  EXPECT_FALSE(after.odometry_jump);
  EXPECT_EQ(after.source, PriorSource::Odometry);
}

// A car's odometry steps 4 m over the 0.4 s of three dropped frames: with
// the scans' times, within its plausible speed, that is motion; 10 m in a
// tenth of a second is not, and without times the step bound alone holds.
TEST(MotionPrior, AStepWithinThePlatformsSpeedOverTheTimeBetweenScansIsMotion) {
  RegistrationParams params = prior_params(OdometryDrift::Planar);
  params.max_speed_mps = 42;
  for (const bool timed : {true, false}) {
    SCOPED_TRACE(timed ? "timed" : "untimed");
    const double no_time = std::numeric_limits<double>::quiet_NaN();
    MotionPrior prior(params);
    prior.update(at(0, 0, 0), at(0, 0, 0), true, timed ? 10.0 : no_time);
    prior.update(at(1, 0, 0), at(1, 0, 0), true, timed ? 10.1 : no_time);
    const Prior dropped = prior.predict(at(5, 0, 0), timed ? 10.5 : no_time);
    EXPECT_EQ(dropped.odometry_jump, !timed);
    if (timed) {
      EXPECT_TRUE(near(dropped.pose, at(5, 0, 0)));
    }
    const Prior leap = prior.predict(at(11, 0, 0), timed ? 10.2 : no_time);  // 100 m/s
    EXPECT_TRUE(leap.odometry_jump);
  }
}

// A tilted sensor on a ground robot, its keyframe registered off its
// odometry in all six directions.
Pose3 tilted(double x, double z, double yaw, double roll) {
  Pose3 p = at(x, 0, yaw);
  p.linear() = p.linear() * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.translation().z() = z;
  return p;
}

TEST(MotionPrior, WithPlanarDriftOnlyTheCorrectionsXYAndYawCarryOn) {
  const Pose3 odometry = tilted(1, 0.3, 0.1, 0.14), next = tilted(1.2, 0.3, 0.15, 0.14);
  Pose3 correction = at(0.02, -0.01, 0.009);
  correction.linear() = correction.linear() * Eigen::AngleAxisd(0.005, Eigen::Vector3d::UnitY()).toRotationMatrix();
  correction.translation().z() = 0.01;
  const Pose3 keyframe = correction * odometry;
  for (const OdometryDrift drift : {OdometryDrift::Planar, OdometryDrift::SixDof}) {
    MotionPrior prior(prior_params(drift));
    prior.update(keyframe, odometry, true);
    const Pose3 got = prior.predict(next).pose;
    if (drift == OdometryDrift::SixDof) {
      EXPECT_TRUE(near(got, keyframe * (odometry.inverse() * next)));
      continue;
    }
    // The odometry's height, roll and pitch; the correction's x, y and yaw.
    EXPECT_TRUE(near(got, at(0.02, -0.01, 0.009) * next));
    EXPECT_NEAR(got.translation().z(), next.translation().z(), 1e-12);
    EXPECT_TRUE(got.linear().row(2).isApprox(next.linear().row(2), 1e-12));  // gravity in the sensor's frame
  }
}

TEST(MotionPrior, WithoutOdometryTheLastScanToScanMotionRepeats) {
  MotionPrior prior(prior_params(OdometryDrift::Planar));
  const Prior first = prior.predict(std::nullopt);
  EXPECT_TRUE(near(first.pose, Pose3::Identity()));
  EXPECT_EQ(first.source, PriorSource::None);
  prior.update(at(0, 0, 0), std::nullopt, true);
  prior.update(at(0.1, 0, 0.05), std::nullopt, false);  // skipped scans count for the velocity
  const Prior again = prior.predict(std::nullopt);
  EXPECT_TRUE(near(again.pose, at(0.1, 0, 0.05) * at(0.1, 0, 0.05)));
  EXPECT_EQ(again.source, PriorSource::Motion);
}

// The odometry's error grows with the distance driven and the angle turned
// since the keyframe its prior counts from: a turn in place is carried in
// the prior, and the search follows it (3 % of a turn at the lever arm),
// up to its reach and then from the coarse levels.
TEST(MotionPrior, AnOdometryPriorCarriesItsMotionSinceTheKeyframe) {
  MotionPrior m(prior_params(OdometryDrift::Planar));
  m.update(at(1, 1, 0), at(1, 1, 0), true);
  m.update(at(1.2, 1, 0.3), at(1.2, 1, 0.3), false);  // skipped: the count stays at the keyframe
  const Prior p = m.predict(at(1.5, 1, M_PI / 2));
  EXPECT_EQ(p.source, PriorSource::Odometry);
  EXPECT_NEAR(p.travelled_m, 0.5, 1e-12);
  EXPECT_NEAR(p.turned_rad, M_PI / 2, 1e-12);
  m.update(p.pose, at(1.5, 1, M_PI / 2), true);
  const Prior next = m.predict(at(1.5, 1, M_PI / 2 + 0.01));
  EXPECT_NEAR(next.travelled_m, 0.0, 1e-12);
  EXPECT_NEAR(next.turned_rad, 0.01, 1e-12);
}

TEST(SearchDistance, AnOdometryPriorsSearchGrowsWithItsTurnUpToTheCoarseLevels) {
  RegistrationParams r;  // 3 % odometry error, 0.1 m distance
  HashParams h;
  h.leaf_m = 0.1;  // the search reaches 0.2 m
  const SearchDistance d(r, h);
  Prior p;
  p.source = PriorSource::Odometry;
  const double lever = 3.0;
  p.turned_rad = 0.1;  // a keyframe's usual: 9 mm at 3 m
  EXPECT_DOUBLE_EQ(d.for_prior(p, lever), 0.1);
  EXPECT_FALSE(d.may_exceed_reach(p, lever));
  p.turned_rad = M_PI / 2;  // 0.14 m
  EXPECT_NEAR(d.for_prior(p, lever), 0.03 * M_PI / 2 * lever, 1e-12);
  EXPECT_FALSE(d.may_exceed_reach(p, lever));
  p.turned_rad = M_PI;  // 0.28 m: past the reach
  EXPECT_DOUBLE_EQ(d.for_prior(p, lever), 0.2);
  EXPECT_TRUE(d.may_exceed_reach(p, lever));
  p.turned_rad = 0;
  p.travelled_m = 5;  // 0.15 m
  EXPECT_NEAR(d.for_prior(p, lever), 0.15, 1e-12);
  Prior motion = p;
  motion.source = PriorSource::Motion;  // a constant-velocity guess: its own rule
  EXPECT_DOUBLE_EQ(d.for_prior(motion, lever), 0.1);
}

}  // namespace
}  // namespace esoc::test
