#include "sim/street.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace esoc::sim {
namespace {

constexpr double kLength = 150.0, kWidth = 40.0;
constexpr double kScanPeriod = 0.1;  // s
constexpr double kSensorHeight = 1.73;

Box box(double x0, double y0, double x1, double y1, double z0, double z1) {
  return {Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)};
}

// The change of lane: kLaneShift to the left over x = kLaneChangeX to
// kLaneChangeX + kLaneChangeLength.
constexpr double kLaneY = 16.75, kLaneShift = 2.5, kLaneChangeX = 60.0, kLaneChangeLength = 25.0;

// How far along the change of lane x is (0 to 1).
double lane_change_at(double x) { return std::clamp((x - kLaneChangeX) / kLaneChangeLength, 0.0, 1.0); }

// Lateral position of the car at x: the right lane, then a smooth change
// (smoothstep) to the next lane.
double lane_y(double x) {
  const double s = lane_change_at(x);
  return kLaneY + kLaneShift * s * s * (3 - 2 * s);
}

// d lane_y / dx.
double lane_slope(double x) {
  const double s = lane_change_at(x);
  return kLaneShift * 6 * s * (1 - s) / kLaneChangeLength;
}

double speed_at(double t) {
  if (t < 3.0) return 4.0 + 2.0 * t;
  if (t < 7.0) return 10.0;
  return 10.0 - 4.0 * std::min(1.0, (t - 7.0) / 2.75);
}

}  // namespace

World street(std::uint64_t seed) {
  World w;
  w.room = Eigen::Vector3d(kLength, kWidth, 1000.0);  // open sky: the ceiling is out of any range
  std::mt19937_64 rng(seed);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (const bool north : {false, true}) {
    // Blocks of buildings, each with its own setback and height, and gaps
    // between some of them (the back wall shows through).
    for (double x = 0; x < kLength;) {
      const double length = uniform(10, 28), setback = uniform(0, 3), height = uniform(6, 24);
      const double x1 = std::min(kLength, x + length);
      w.boxes.push_back(north ? box(x, 30 + setback, x1, kWidth, 0, height) : box(x, 0, x1, 10 - setback, 0, height));
      x = x1 + (uniform(0, 1) < 0.4 ? uniform(3, 8) : 0.0);
    }
    // Parked cars along the kerb.
    for (double x = uniform(0, 10); x < kLength - 5;) {
      const double length = uniform(4, 5);
      w.boxes.push_back(north ? box(x, 25, x + length, 26.8, 0, uniform(1.4, 1.7))
                              : box(x, 13.2, x + length, 15, 0, uniform(1.4, 1.7)));
      x += length + uniform(1, 14);
    }
    // Poles at the kerb, trees on the pavement (a trunk and a crown).
    for (double x = uniform(5, 15); x < kLength; x += uniform(12, 20)) {
      const double y = north ? 27.4 : 12.4;
      w.boxes.push_back(box(x, y, x + 0.25, y + 0.25, 0, 6));
    }
    for (double x = uniform(5, 15); x < kLength - 3; x += uniform(8, 15)) {
      if (uniform(0, 1) < 0.5) continue;
      const double y = north ? 28.5 : 10.8, crown = uniform(2, 3.5);
      w.boxes.push_back(box(x, y, x + 0.4, y + 0.4, 0, 2.5));
      w.boxes.push_back(box(x + 0.2 - crown / 2, y + 0.2 - crown / 2, x + 0.2 + crown / 2, y + 0.2 + crown / 2, 2.5,
                            2.5 + crown));
    }
  }
  return w;
}

std::vector<Pose3> drive_down_street() {
  std::vector<Pose3> poses;
  double x = 30.0;
  for (int i = 0; i * kScanPeriod <= 9.75 + 1e-9; ++i) {
    Pose3 p = Pose3::Identity();
    p.linear() = Eigen::AngleAxisd(std::atan(lane_slope(x)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation() = Eigen::Vector3d(x, lane_y(x), kSensorHeight);
    poses.push_back(p);
    // Along the path: the speed at the middle of the step, the x it advances.
    const double ds = speed_at((i + 0.5) * kScanPeriod) * kScanPeriod;
    x += ds / std::sqrt(1 + std::pow(lane_slope(x), 2));
  }
  return poses;
}

World with_traffic(World street, const std::vector<Pose3>& drive, std::size_t scan) {
  constexpr double kCarLength = 4.5, kCarHalfWidth = 0.9, kCarHeight = 1.5;
  constexpr double kLead = 8.0, kFollow = 10.0, kOncomingY = 23.0, kOncomingSpeed = 10.0, kOncomingGap = 25.0;
  auto car = [](double rear_x, double y) {
    return box(rear_x, y - kCarHalfWidth, rear_x + kCarLength, y + kCarHalfWidth, 0, kCarHeight);
  };
  const Eigen::Vector3d at = drive.at(scan).translation();
  street.boxes.push_back(car(at.x() + kLead, at.y()));
  street.boxes.push_back(car(at.x() - kFollow - kCarLength, at.y()));
  const double t = scan * kScanPeriod;
  for (int k = 0; k < 6; ++k) street.boxes.push_back(car(kLength - kOncomingSpeed * t - kOncomingGap * k, kOncomingY));
  return street;
}

}  // namespace esoc::sim
