// What carries the LiDAR, guessed from one scan (core/platform), and the
// hash engine's defaults that follow it (resolve_params).
#include <string>

#include "core/param_table.hpp"
#include "core/platform.hpp"
#include "io/pcd.hpp"
#include "sim/lidar.hpp"
#include "sim/street.hpp"
#include "sim/trajectory.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

std::vector<float> room_scan(double tilt_deg, double noise, std::uint64_t seed) {
  sim::Drive d;
  d.mount_pitch_deg = tilt_deg;
  return scan_at(sim::furnished_room(seed), sim::loop_around_table(d).front(), seed, noise);
}

TEST(Platform, ALevelSensorLowOverAFloorIsAGroundRobot) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlatformGuess g = guess_platform(room_scan(0, 0.02, seed));
    EXPECT_EQ(g.platform, Platform::Ground) << seed;
    EXPECT_NEAR(g.ground_height_m, 0.40, 0.01) << seed;  // the simulated RS-16's mount
    EXPECT_LT(g.tilt_deg, 1.0) << seed;
    EXPECT_EQ(g.range_m, 6) << seed;  // the room's returns, half again
  }
}

TEST(Platform, ALevelSensorHighOverARoadIsACar) {
  std::mt19937_64 rng(1);
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.range_noise_m = 0.02;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlatformGuess g = guess_platform(sim::scan(sim::street(seed), sim::drive_down_street().front(), sensor, rng));
    EXPECT_EQ(g.platform, Platform::Car) << seed;
    EXPECT_NEAR(g.ground_height_m, 1.73, 0.02) << seed;
    EXPECT_GE(g.range_m, 25) << seed;  // the street spans more: at most 30
    EXPECT_LE(g.range_m, 30) << seed;
  }
}

TEST(Platform, ATiltedSensorIsHandHeld) {
  for (const double tilt : {5.0, 30.0}) {
    const PlatformGuess g = guess_platform(room_scan(tilt, 0.0, 1));
    EXPECT_EQ(g.platform, Platform::Handheld) << tilt;
    EXPECT_NEAR(g.tilt_deg, tilt, 0.2) << tilt;
  }
}

TEST(Platform, NoGroundBelowTheSensorIsHandHeldAndFound) {
  const PlatformGuess none = guess_platform({});
  EXPECT_FALSE(none.ground_found);
  EXPECT_EQ(none.platform, Platform::Handheld);
  EXPECT_EQ(none.range_m, 5);  // at least 5
  const PlatformGuess ball = guess_platform(random_cloud(2, 20000, 3.0f));  // no plane holds a fifth
  EXPECT_FALSE(ball.ground_found);
}

// Real scans: MulRan's car (an OS1-64 1.6 m up), BALM's hand-held walk
// (its first scan level within 2.5 degrees: taken for a car, which shares
// its defaults but the drift), nebula's standing sensors.
TEST(Platform, RealScansAreGuessedAsTheirRecordingsWere) {
  const PlatformGuess car = guess_platform(read_pcd(test_data("mulran_seosan01/scans/000000.pcd")));
  EXPECT_EQ(car.platform, Platform::Car);
  EXPECT_NEAR(car.ground_height_m, 1.63, 0.05);
  const PlatformGuess walk = guess_platform(read_pcd(test_data("balm_indoor_15m/scans/full127.pcd")));
  EXPECT_NE(walk.platform, Platform::Ground);
  EXPECT_NEAR(walk.ground_height_m, 1.56, 0.05);
}

TEST(Platform, TheSameScanGivesTheSameGuess) {
  const std::vector<float> scan = room_scan(0, 0.02, 3);
  const PlatformGuess a = guess_platform(scan), b = guess_platform(scan);
  EXPECT_EQ(a.ground_height_m, b.ground_height_m);
  EXPECT_EQ(a.tilt_deg, b.tilt_deg);
}

TEST(Platform, TheDefaultsFollowThePlatformAndGivenFlagsWin) {
  const std::vector<float> room = room_scan(0, 0.0, 1);
  const Params ground = resolve_params({{"engine", "hash"}}, &room);
  EXPECT_EQ(ground.hash.platform, Platform::Ground);
  EXPECT_EQ(ground.scan.max_range_m, 6);
  EXPECT_EQ(ground.scan.floor_z_m, -0.38);  // the paper's, from the 0.40 m mount
  EXPECT_EQ(ground.scan.min_range_m, 0);
  EXPECT_EQ(ground.registration.odometry_drift, OdometryDrift::Planar);
  const Params car = resolve_params({{"engine", "hash"}, {"platform", "car"}}, &room);
  EXPECT_EQ(car.scan.floor_z_m, -car.scan.max_range_m);  // no cut within scope
  EXPECT_EQ(car.scan.min_range_m, 0.6);                   // a tenth of the range, the car's own body
  const Params hand = resolve_params({{"engine", "hash"}, {"platform", "handheld"}}, &room);
  EXPECT_EQ(hand.registration.odometry_drift, OdometryDrift::SixDof);
  EXPECT_EQ(hand.registration.degeneracy, default_registration_degeneracy(OdometryDrift::SixDof));
  const std::vector<float> street = street_scans(sim::sixty_four_beams(), 1, false).front();
  const Params car_street = resolve_params({{"engine", "hash"}}, &street);
  EXPECT_EQ(car_street.scan.min_range_m, car_street.scan.max_range_m / 10);  // 2.9 m: at most 3
  const Params given = resolve_params({{"engine", "hash"}, {"platform", "car"}, {"range", "12"}, {"floor", "-0.5"},
                                       {"min-range", "1"}, {"odometry-drift", "6dof"}},
                                      &room);
  EXPECT_EQ(given.scan.max_range_m, 12);
  EXPECT_EQ(given.hash.leaf_m, 0.12);
  EXPECT_EQ(given.scan.floor_z_m, -0.5);
  EXPECT_EQ(given.scan.min_range_m, 1);
  EXPECT_EQ(given.registration.odometry_drift, OdometryDrift::SixDof);
  // The paper engine keeps the paper's, whatever the scan.
  const Params paper = resolve_params({}, &room);
  EXPECT_EQ(paper.scan.max_range_m, 2);
  EXPECT_EQ(paper.scan.floor_z_m, -0.38);
  try {
    resolve_params({{"engine", "hash"}, {"platform", "boat"}});
    ADD_FAILURE() << "boat accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("--platform"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace esoc::test
