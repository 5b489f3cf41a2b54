#include "sim/odometry.hpp"

#include <cmath>
#include <random>

namespace esoc::sim {

std::vector<Pose3> dead_reckon(const std::vector<Pose3>& truth, const OdometryErrors& e, std::uint64_t seed) {
  if (truth.empty() || !e.any()) return truth;
  std::mt19937_64 rng(seed ^ 0x6f646f6du);  // independent of the range noise stream
  std::normal_distribution<double> walk(0.0, e.gyro_walk * std::sqrt(e.scan_period_s));
  std::vector<Pose3> believed{truth.front()};
  PlanarPose b = planar(truth.front());
  double bias = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    // The true increment in the robot's frame: distance travelled and turn.
    const PlanarPose p0 = planar(truth[i - 1]), p1 = planar(truth[i]);
    const double c = std::cos(p0.yaw), s = std::sin(p0.yaw);
    const double forward = c * (p1.x - p0.x) + s * (p1.y - p0.y);
    const double lateral = -s * (p1.x - p0.x) + c * (p1.y - p0.y);
    const double turn = wrap_angle(p1.yaw - p0.yaw);
    bias += walk(rng);
    const double measured_turn = turn * (1.0 + e.gyro_scale) + bias * e.scan_period_s;
    const double bf = forward * (1.0 + e.wheel_scale), bl = lateral * (1.0 + e.wheel_scale);
    b.x += std::cos(b.yaw) * bf - std::sin(b.yaw) * bl;
    b.y += std::sin(b.yaw) * bf + std::cos(b.yaw) * bl;
    b.yaw = wrap_angle(b.yaw + measured_turn);
    // Keep the true mounting (height, tilt): only the planar part drifts.
    const double true_yaw = p1.yaw;
    Pose3 q = truth[i];
    q.linear() = Eigen::AngleAxisd(b.yaw - true_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * truth[i].linear();
    q.translation().x() = b.x;
    q.translation().y() = b.y;
    believed.push_back(q);
  }
  return believed;
}

}  // namespace esoc::sim
