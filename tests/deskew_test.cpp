// Motion within a sweep (core/deskew): each point's place in the sweep from
// the azimuth order, and the points moved to the scan's reference pose.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/deskew.hpp"
#include "core/param_table.hpp"
#include "core/pipeline.hpp"
#include "sim/lidar.hpp"
#include "sim/street.hpp"
#include "sim/trajectory.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// A spinning sensor's sweep in firing order: `columns` azimuth steps
// counter-clockwise from `start` (or clockwise), `beams` points a column,
// each at range 4-8 m.
std::vector<float> sweep(int columns, int beams, double start, bool clockwise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> range(4, 8);
  std::vector<float> xyz;
  for (int c = 0; c < columns; ++c) {
    const double az = start + (clockwise ? -1 : 1) * 2 * M_PI * c / columns;
    for (int b = 0; b < beams; ++b) {
      const double el = (-15 + 2 * b) * M_PI / 180, r = range(rng);
      xyz.insert(xyz.end(), {static_cast<float>(r * std::cos(el) * std::cos(az)),
                             static_cast<float>(r * std::cos(el) * std::sin(az)), static_cast<float>(r * std::sin(el))});
    }
  }
  return xyz;
}

TEST(Deskew, PhasesRunFromTheFirstPointsAzimuthTheWayTheSensorTurns) {
  for (const bool clockwise : {false, true}) {
    for (const double start : {0.0, M_PI, -2.0}) {
      const int columns = 1800, beams = 16;
      const std::vector<float> phases = phases_from_azimuth(sweep(columns, beams, start, clockwise, 1));
      ASSERT_EQ(phases.size(), std::size_t(columns) * beams) << clockwise << " " << start;
      double worst = 0;
      for (int c = 0; c < columns; ++c)
        for (int b = 0; b < beams; ++b)
          worst = std::max(worst, std::fabs(phases[c * beams + b] - (static_cast<double>(c) / columns - 0.5)));
      EXPECT_LT(worst, 1e-4) << clockwise << " " << start;  // a ten-thousandth of a sweep
    }
  }
}

TEST(Deskew, ACloudInNoSpinningOrderHasNoPhases) {
  std::vector<float> xyz = sweep(1800, 16, 0, false, 2);
  std::vector<std::size_t> order(xyz.size() / 3);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937_64(3));
  std::vector<float> shuffled;
  for (const std::size_t i : order) shuffled.insert(shuffled.end(), &xyz[3 * i], &xyz[3 * i + 3]);
  EXPECT_TRUE(phases_from_azimuth(shuffled).empty());
  EXPECT_TRUE(phases_from_azimuth({}).empty());
  EXPECT_TRUE(phases_from_azimuth({1, 0, 0, 0, 1, 0}).empty());  // two points show no order
}

TEST(Deskew, NonFinitePointsKeepTheirPlaceAndPhaseZero) {
  std::vector<float> xyz = sweep(1800, 16, 0, false, 4);
  xyz[3 * 100] = std::nanf("");
  xyz[3 * 101] = xyz[3 * 101 + 1] = 0;  // on the axis: no azimuth
  const std::vector<float> phases = phases_from_azimuth(xyz);
  ASSERT_EQ(phases.size(), xyz.size() / 3);
  EXPECT_EQ(phases[100], 0.0f);
  EXPECT_EQ(phases[101], 0.0f);
}

// A sensor turning and moving at a constant rate over its sweep: each point
// measured from where the sensor was as it fired, moved back to the
// sweep's middle, is where the point is seen from there.
TEST(Deskew, PointsMoveToWhereTheReferencePoseSeesThem) {
  for (const double turn_deg : {0.0, 5.7, -20.0}) {
    for (const double metres : {0.0, 1.0}) {
      Pose3 step = Pose3::Identity();  // over one sweep
      step.linear() = Eigen::AngleAxisd(turn_deg * M_PI / 180, Eigen::Vector3d(0.1, 0, 1).normalized()).toRotationMatrix();
      step.translation() = Eigen::Vector3d(metres, 0.2 * metres, 0);
      const int columns = 1800, beams = 4;
      std::vector<float> measured = sweep(columns, beams, 0, false, 5);
      std::vector<Eigen::Vector3d> truth;
      const Eigen::AngleAxisd whole(step.linear());
      for (int c = 0; c < columns; ++c) {
        const double f = static_cast<double>(c) / columns - 0.5;
        const Eigen::AngleAxisd part(f * whole.angle(), whole.axis());
        for (int b = 0; b < beams; ++b) {
          const float* p = &measured[3 * (c * beams + b)];
          truth.push_back(part * Eigen::Vector3d(p[0], p[1], p[2]) + f * step.translation());
        }
      }
      const std::vector<float> phases = phases_from_azimuth(measured);
      deskew(measured, phases, step);
      double worst = 0;
      for (std::size_t i = 0; i < truth.size(); ++i)
        worst = std::max(worst, (Eigen::Vector3d(measured[3 * i], measured[3 * i + 1], measured[3 * i + 2]) - truth[i]).norm());
      EXPECT_LT(worst, 2e-4) << turn_deg << " deg, " << metres << " m";  // 0.2 mm at 8 m
    }
  }
}

TEST(Deskew, TheSmearIsTheSweepsTranslationAndArc) {
  Pose3 step = Pose3::Identity();
  step.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  step.translation() = Eigen::Vector3d(0.3, 0.4, 0);
  EXPECT_NEAR(smear_m(step, 1.0, 5.0), 0.5 + 0.5, 1e-12);
  EXPECT_NEAR(smear_m(step, 0.5, 5.0), 0.5, 1e-12);
  EXPECT_EQ(smear_m(Pose3::Identity(), 1.0, 5.0), 0.0);
}

TEST(Deskew, APhaseForEveryPointIsRequired) {
  std::vector<float> xyz = {1, 2, 3};
  EXPECT_THROW(deskew(xyz, {}, Pose3::Identity()), std::invalid_argument);
}

// A car's swept scans mapped from their own per-point times (a driver's
// time field) and from their azimuth order alone: when the two agree the
// deskew is the same, bit for bit, and the record says where it came from.
TEST(Deskew, ACloudsOwnTimesDeskewAsItsAzimuthOrderDoes) {
  const sim::World world = sim::street(1);
  std::vector<Pose3> poses = sim::drive_down_street();
  poses.resize(6);
  const sim::Lidar sensor = sim::sixty_four_beams();
  Params p = resolve_params({{"engine", "hash"}, {"registration", "off"}, {"range", "30"}, {"floor", "-100"}});
  Pipeline by_times = pipeline_on("reference", p), by_azimuth = pipeline_on("reference", p);
  std::mt19937_64 rng(1);
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const sim::Sweep sweep{sim::pose_between(poses, i - 0.5), sim::pose_between(poses, i + 0.5)};
    const std::vector<float> xyz = sim::scan(world, sweep, sensor, rng);
    std::vector<float> times = phases_from_azimuth(xyz);
    ASSERT_FALSE(times.empty());
    for (float& t : times) t *= static_cast<float>(kSweepS);
    const ScanRecord a = by_times.process(i, xyz, poses[i], 0.1 * i, &times);
    const ScanRecord b = by_azimuth.process(i, xyz, poses[i], 0.1 * i);
    EXPECT_EQ(a.deskewed, b.deskewed == Deskewed::No ? Deskewed::No : Deskewed::Times) << i;
    EXPECT_EQ(b.deskewed, i == 0 ? Deskewed::No : Deskewed::Azimuth) << i;  // the first: mapped again once the motion is known
    EXPECT_EQ(a.map_size, b.map_size) << i;
  }
  EXPECT_TRUE(same_bits(by_times.map(Frame::World), by_azimuth.map(Frame::World)));
}

}  // namespace
}  // namespace esoc::test
