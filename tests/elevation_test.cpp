// The elevation correction (host/core/elevation.hpp) and the simulator's
// elevation error it undoes.
#include "core/elevation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sim/lidar.hpp"
#include "core/pose.hpp"
#include "sim/world.hpp"

namespace esoc {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Polar {
  double range, azimuth, elevation;
};

Polar polar(const float* p) {
  const double x = p[0], y = p[1], z = p[2];
  return {std::sqrt(x * x + y * y + z * z), std::atan2(y, x), std::atan2(z, std::hypot(x, y))};
}

// Seeded points at every azimuth, elevations of -60 to +60 degrees, ranges
// of 0.5 to 120 m.
std::vector<float> spread_points(std::uint64_t seed, std::size_t n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> az(-M_PI, M_PI), el(-60 * kDeg, 60 * kDeg), range(0.5, 120);
  std::vector<float> xyz;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = az(rng), e = el(rng), r = range(rng);
    xyz.insert(xyz.end(),
               {float(r * std::cos(e) * std::cos(a)), float(r * std::cos(e) * std::sin(a)), float(r * std::sin(e))});
  }
  return xyz;
}

TEST(Elevation, ACorrectionRaisesEachPointsElevationKeepingItsRangeAndAzimuth) {
  for (const double deg : {0.205, -1.5, 10.0}) {
    SCOPED_TRACE(deg);
    const std::vector<float> before = spread_points(7, 5000);
    std::vector<float> after = before;
    correct_elevation(after, deg);
    for (std::size_t i = 0; i < before.size(); i += 3) {
      const Polar a = polar(&before[i]), b = polar(&after[i]);
      // Single precision: a few parts in 10^7 of the range, in metres and radians.
      EXPECT_NEAR(b.elevation - a.elevation, deg * kDeg, 1e-6) << "point " << i / 3;
      EXPECT_NEAR(b.azimuth, a.azimuth, 1e-6) << "point " << i / 3;
      EXPECT_NEAR(b.range, a.range, 1e-6 * a.range) << "point " << i / 3;
    }
  }
}

TEST(Elevation, PointsOnTheAxisOrNotFiniteKeepTheirValues) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> before = {0,   0, 0, 0, 0,    5, 0, 0, -2,   // on the z axis
                                     nan, 1, 1, 1, nan,  1, 1, 1, nan,  // not a number
                                     inf, 1, 1, 1, -inf, 1, 1, 1, inf,  // infinite
                                     3,   4, 0};                        // finite, off the axis
  std::vector<float> after = before;
  correct_elevation(after, 0.205);
  for (std::size_t i = 0; i + 3 < before.size(); ++i) {
    if (std::isnan(before[i])) EXPECT_TRUE(std::isnan(after[i])) << "value " << i;
    else EXPECT_EQ(after[i], before[i]) << "value " << i;
  }
  // The last point, finite and off the axis, is turned.
  EXPECT_NEAR(after.back(), 5 * std::sin(0.205 * kDeg), 1e-6);
}

TEST(Elevation, NoCorrectionLeavesTheBytesAsTheyAre) {
  const std::vector<float> before = spread_points(8, 1000);
  std::vector<float> after = before;
  correct_elevation(after, 0.0);
  EXPECT_EQ(std::memcmp(after.data(), before.data(), before.size() * sizeof(float)), 0);
}

// A LiDAR whose beams fire 0.5 degrees above what it reports bends a room
// into a bowl: far floor points lie centimetres below the floor. Corrected
// by as much, every point is back on a surface.
TEST(Elevation, TheCorrectionPutsTheSimulatorsMiscalibratedPointsBackOnTheSurfaces) {
  const sim::World room = sim::furnished_room(1);
  sim::Lidar sensor;
  sensor.elevation_error_deg = 0.5;
  Pose3 pose = Pose3::Identity();
  pose.translation() = Eigen::Vector3d(2.0, 2.5, 0.4);
  std::mt19937_64 rng(1);
  std::vector<float> xyz = sim::scan(room, pose, sensor, rng);
  ASSERT_GT(xyz.size(), 3u * 10000);
  auto worst_off = [&](const std::vector<float>& points) {
    double worst = 0;
    for (std::size_t i = 0; i < points.size(); i += 3)
      worst =
          std::max(worst, sim::surface_distance(room, pose * Eigen::Vector3d(points[i], points[i + 1], points[i + 2])));
    return worst;
  };
  EXPECT_GT(worst_off(xyz), 0.02);
  correct_elevation(xyz, 0.5);
  EXPECT_LT(worst_off(xyz), 1e-4);
}

}  // namespace
}  // namespace esoc
