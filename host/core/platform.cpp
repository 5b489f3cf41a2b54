#include "core/platform.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace esoc {
namespace {

// The ground: the plane through the most returns below the sensor, 0.5 to
// 20 m away horizontally, within kInlier, among planes through three of
// them drawn kTrials times by a fixed-seed generator (a linear
// congruential one: the same draws everywhere).
constexpr double kInlier = 0.03;  // m: a few times a LiDAR's range noise
constexpr int kTrials = 200;
constexpr int kRefits = 5;
constexpr double kRefitBand = 0.015;  // m: half the search's, so that the feet of walls and boxes count less
constexpr std::size_t kMaxCandidates = 4096;  // every k-th below the sensor
// A ground robot's sensor is level (its mount, not its motion, sets the
// tilt) and low; a car's is level and high; a hand-held one is tilted.
constexpr double kLevelDeg = 3.0;
constexpr double kGroundRobotHeight = 1.0;  // m
// A plane holding less than this share of the candidates is not the ground.
constexpr double kMinGroundShare = 0.2;

struct Lcg {
  std::uint64_t state = 1;
  std::size_t below(std::size_t n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>((state >> 33) % n);
  }
};

}  // namespace

const char* platform_name(Platform p) {
  switch (p) {
    case Platform::Auto: return "auto";
    case Platform::Ground: return "ground";
    case Platform::Car: return "car";
    case Platform::Handheld: return "handheld";
  }
  return "?";
}

PlatformGuess guess_platform(const std::vector<float>& xyz) {
  PlatformGuess g;
  std::vector<double> ranges;
  std::vector<Eigen::Vector3d> below;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const Eigen::Vector3d p(xyz[i], xyz[i + 1], xyz[i + 2]);
    if (!p.allFinite() || p.isZero()) continue;
    ranges.push_back(p.norm());
    const double horizontal = p.head<2>().norm();
    if (p.z() < -0.1 && horizontal >= 0.5 && horizontal <= 20) below.push_back(p);
  }
  if (!ranges.empty()) {
    const auto at = ranges.begin() + static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(ranges.size() - 1));
    std::nth_element(ranges.begin(), at, ranges.end());
    g.range_m = std::clamp(std::ceil(1.5 * *at), 5.0, 30.0);
  }
  if (below.size() > kMaxCandidates) {
    const std::size_t stride = (below.size() + kMaxCandidates - 1) / kMaxCandidates;
    std::vector<Eigen::Vector3d> kept;
    for (std::size_t k = 0; k < below.size(); k += stride) kept.push_back(below[k]);
    below.swap(kept);
  }
  if (below.size() < 3) return g;
  Lcg rng;
  std::size_t best = 0;
  Eigen::Vector3d best_normal = Eigen::Vector3d::UnitZ();
  double best_offset = 0;
  for (int t = 0; t < kTrials; ++t) {
    const Eigen::Vector3d &a = below[rng.below(below.size())], &b = below[rng.below(below.size())],
                          &c = below[rng.below(below.size())];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-6) continue;
    n.normalize();
    if (n.z() < 0) n = -n;  // facing the sensor above it
    const double offset = n.dot(a);
    std::size_t inliers = 0;
    for (const Eigen::Vector3d& p : below) inliers += std::fabs(n.dot(p) - offset) < kInlier;
    if (inliers > best) best = inliers, best_normal = n, best_offset = offset;
  }
  if (static_cast<double>(best) < kMinGroundShare * static_cast<double>(below.size())) return g;
  // Refined by least squares over its inliers, chosen again about each
  // refit: the plane through their centroid across the direction they
  // spread least in (a plane through three noisy returns is off by up to
  // the band's width).
  for (int refit = 0; refit < kRefits; ++refit) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (const Eigen::Vector3d& p : below)
      if (std::fabs(best_normal.dot(p) - best_offset) < kRefitBand) centroid += p, ++n;
    if (n < 3) break;
    centroid /= static_cast<double>(n);
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : below)
      if (std::fabs(best_normal.dot(p) - best_offset) < kRefitBand) spread += (p - centroid) * (p - centroid).transpose();
    best_normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(0);
    if (best_normal.z() < 0) best_normal = -best_normal;
    best_offset = best_normal.dot(centroid);
  }
  g.ground_found = true;
  g.ground_height_m = -best_offset;  // the origin's distance above the plane
  g.tilt_deg = std::acos(std::clamp(best_normal.z(), -1.0, 1.0)) * 180.0 / M_PI;
  if (g.tilt_deg > kLevelDeg || g.ground_height_m <= 0) g.platform = Platform::Handheld;
  else g.platform = g.ground_height_m < kGroundRobotHeight ? Platform::Ground : Platform::Car;
  return g;
}

}  // namespace esoc
