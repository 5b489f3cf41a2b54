#include "core/deskew.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace esoc {
namespace {

// Consecutive points whose azimuths differ by more than this are not
// neighbours in the sweep (a new ring, a gap); by less, the same firing.
constexpr float kMaxAzimuthStep = 0.05f;  // rad, 2.9 degrees
constexpr float kMinAzimuthStep = 1e-5f;  // rad
// The share of neighbour steps that must turn one way for the order to be a
// spin: a spinning LiDAR's are all one way, a shuffled cloud's half.
constexpr double kSpinShare = 0.9;
constexpr std::size_t kMinSteps = 64;

bool finite(const float* p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

// An azimuth difference into [-pi, pi]: both azimuths are within it.
float wrap_pi(float d) {
  constexpr float kPi = static_cast<float>(M_PI);
  return d > kPi ? d - 2 * kPi : d < -kPi ? d + 2 * kPi : d;
}

// atan2 within 2e-4 rad (3e-5 of a sweep), several times faster than
// std::atan2: a phase needs a thousandth of a sweep, and a 64-beam scan
// has 120,000 points.
float azimuth_of(float x, float y) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float a = std::min(ax, ay) / std::max(ax, ay), s = a * a;
  float r = ((-0.0464964749f * s + 0.15931422f) * s - 0.327622764f) * s * a + a;
  if (ay > ax) r = static_cast<float>(M_PI_2) - r;
  if (x < 0) r = static_cast<float>(M_PI) - r;
  return y < 0 ? -r : r;
}

}  // namespace

void phases_from_azimuth(const std::vector<float>& xyz, std::vector<float>& phases) {
  // One pass for the azimuths (into `phases`, NaN where there is none) and
  // the way they turn, one to make them phases: no other buffer, as a
  // 64-beam scan's 120,000 points would page one in at every scan.
  const std::size_t n = xyz.size() / 3;
  const float none = std::nanf("");
  phases.resize(n);
  std::size_t ahead = 0, behind = 0;
  float last = none, cut = none;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &xyz[3 * i];
    if (!finite(p) || (p[0] == 0 && p[1] == 0)) {
      phases[i] = none;
      continue;
    }
    const float a = phases[i] = azimuth_of(p[0], p[1]);
    if (std::isnan(cut)) cut = a;
    if (!std::isnan(last)) {
      const float d = wrap_pi(a - last);
      if (std::fabs(d) >= kMinAzimuthStep && std::fabs(d) <= kMaxAzimuthStep) ++(d > 0 ? ahead : behind);
    }
    last = a;
  }
  const std::size_t steps = ahead + behind;
  // A column of beams fires at one azimuth: a 64-beam sweep steps once in 64 points.
  if (steps < std::max<std::size_t>(kMinSteps, n / 128) ||
      static_cast<double>(std::max(ahead, behind)) < kSpinShare * static_cast<double>(steps)) {
    phases.clear();
    return;
  }
  const float turn = ahead > behind ? 1.0f : -1.0f, full = static_cast<float>(2.0 * M_PI);
  for (float& f : phases) {
    if (std::isnan(f)) {
      f = 0;
      continue;
    }
    float swept = turn * (f - cut);  // from the cut, the way the sensor turns: (-2 pi, 2 pi)
    if (swept < 0) swept += full;
    f = swept / full - 0.5f;
  }
}

double azimuth_steps_per_sweep(double step_s, double shortest_step_s) {
  if (!(step_s > 0) || step_s > kMaxAzimuthStepS) return 0;
  return std::min(kSweepS, shortest_step_s) / step_s;
}

double smear_m(const Pose3& step, double sweep_steps, double lever_m) {
  const double angle = Eigen::AngleAxisd(step.linear()).angle();
  return std::fabs(sweep_steps) * (step.translation().norm() + angle * lever_m);
}

void deskew(std::vector<float>& xyz, const std::vector<float>& phases, const Pose3& step, double scale) {
  if (phases.size() != xyz.size() / 3) throw std::invalid_argument("deskew: a phase per point is needed");
  const Eigen::AngleAxisd turn(step.linear());
  const Eigen::Vector3f k = turn.axis().cast<float>(), v = (scale * step.translation()).cast<float>();
  const auto theta = static_cast<float>(scale * turn.angle());
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const float f = phases[i];
    if (f == 0) continue;
    // Rodrigues' rotation by f theta about k, its sine and versine from
    // their series (f theta is at most a sweep's turn: within 1e-8 at 20
    // degrees), no trigonometry per point.
    const float a = f * theta, a2 = a * a;
    const float sine = a * (1 - a2 / 6 * (1 - a2 / 20)), versine = a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30));
    float* p = &xyz[3 * i];
    const Eigen::Vector3f q(p[0], p[1], p[2]);
    const Eigen::Vector3f kq = k.cross(q);
    const Eigen::Vector3f moved = q + sine * kq + versine * k.cross(kq) + f * v;
    p[0] = moved.x(), p[1] = moved.y(), p[2] = moved.z();
  }
}

}  // namespace esoc
