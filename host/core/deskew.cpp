#include "core/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace esoc {
namespace {

// Consecutive points whose azimuths differ by more than this are not
// neighbours in the sweep (a new ring, a gap); by less, the same firing.
constexpr double kMaxAzimuthStep = 0.05;  // rad, 2.9 degrees
constexpr double kMinAzimuthStep = 1e-5;  // rad
// The share of neighbour steps that must turn one way for the order to be a
// spin: a spinning LiDAR's are all one way, a shuffled cloud's half.
constexpr double kSpinShare = 0.9;
constexpr std::size_t kMinSteps = 64;

bool finite(const float* p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }

// atan2 within 1e-5 rad, several times faster than std::atan2: a phase
// needs a thousandth of a sweep, and a 64-beam scan has 120,000 points.
float azimuth_of(float x, float y) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float a = std::min(ax, ay) / std::max(ax, ay), s = a * a;
  float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
  if (ay > ax) r = static_cast<float>(M_PI_2) - r;
  if (x < 0) r = static_cast<float>(M_PI) - r;
  return y < 0 ? -r : r;
}

}  // namespace

std::vector<float> phases_from_azimuth(const std::vector<float>& xyz) {
  const std::size_t n = xyz.size() / 3;
  std::vector<double> azimuth(n, std::nan(""));
  for (std::size_t i = 0; i < n; ++i)
    if (finite(&xyz[3 * i]) && (xyz[3 * i] != 0 || xyz[3 * i + 1] != 0))
      azimuth[i] = azimuth_of(xyz[3 * i], xyz[3 * i + 1]);
  std::size_t ahead = 0, behind = 0;
  double last = std::nan(""), cut = std::nan("");
  for (const double a : azimuth) {
    if (std::isnan(a)) continue;
    if (std::isnan(cut)) cut = a;
    const double d = std::isnan(last) ? 0.0 : wrap_pi(a - last);
    last = a;
    if (std::fabs(d) < kMinAzimuthStep || std::fabs(d) > kMaxAzimuthStep) continue;
    ++(d > 0 ? ahead : behind);
  }
  const std::size_t steps = ahead + behind;
  // A column of beams fires at one azimuth: a 64-beam sweep steps once in 64 points.
  if (steps < std::max<std::size_t>(kMinSteps, n / 128) ||
      static_cast<double>(std::max(ahead, behind)) < kSpinShare * static_cast<double>(steps))
    return {};
  const double turn = ahead > behind ? 1.0 : -1.0;
  std::vector<float> phases(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(azimuth[i])) continue;
    double swept = turn * (azimuth[i] - cut);  // from the cut, the way the sensor turns
    swept -= 2.0 * M_PI * std::floor(swept / (2.0 * M_PI));
    phases[i] = static_cast<float>(swept / (2.0 * M_PI) - 0.5);
  }
  return phases;
}

double azimuth_steps_per_sweep(double step_s, double shortest_step_s) {
  if (!(step_s > 0) || step_s > kMaxAzimuthStepS) return 0;
  return std::min(kSweepS, shortest_step_s) / step_s;
}

double smear_m(const Pose3& step, double sweep_steps, double lever_m) {
  const double angle = Eigen::AngleAxisd(step.linear()).angle();
  return std::fabs(sweep_steps) * (step.translation().norm() + angle * lever_m);
}

void deskew(std::vector<float>& xyz, const std::vector<float>& phases, const Pose3& step) {
  if (phases.size() != xyz.size() / 3) throw std::invalid_argument("deskew: a phase per point is needed");
  const Eigen::AngleAxisd turn(step.linear());
  const Eigen::Vector3d omega = turn.angle() * turn.axis(), v = step.translation();
  const double theta_sq = turn.angle() * turn.angle();
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const double f = phases[i];
    if (f == 0) continue;
    // The rotation by f of the step's angle without a sine per point: a
    // quaternion of vector part tan(f theta / 2) along the axis, normalised,
    // the tangent to third order (within 1e-6 rad at a 20-degree sweep).
    const double half = 0.5 * f * (1.0 + f * f * theta_sq / 12.0);
    const Eigen::Quaterniond q = Eigen::Quaterniond(1.0, half * omega.x(), half * omega.y(), half * omega.z()).normalized();
    float* p = &xyz[3 * i];
    const Eigen::Vector3d moved = q * Eigen::Vector3d(p[0], p[1], p[2]) + f * v;
    p[0] = static_cast<float>(moved.x()), p[1] = static_cast<float>(moved.y()), p[2] = static_cast<float>(moved.z());
  }
}

}  // namespace esoc
