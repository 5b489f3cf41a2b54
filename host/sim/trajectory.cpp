#include "sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/pose_track.hpp"

namespace esoc::sim {
namespace {

// The LiDAR's pose: the robot's planar pose, then the sensor's mounting tilt.
Pose3 pose_at(double x, double y, double yaw, const Drive& d) {
  return pose_xyz_rpy(x, y, d.sensor_height_m, d.mount_roll_deg * M_PI / 180.0, d.mount_pitch_deg * M_PI / 180.0,
                      yaw);
}

}  // namespace

std::vector<Pose3> loop_around_table(const Drive& d) {
  const double corners[4][2] = {{1.5, 1.5}, {5.5, 1.5}, {5.5, 3.5}, {1.5, 3.5}};
  const double step = d.speed_mps / d.scan_rate_hz, turn = d.turn_rate_radps / d.scan_rate_hz;
  std::vector<Pose3> poses;
  double yaw = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    const double* a = corners[leg];
    const double* b = corners[(leg + 1) % 4];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int steps = static_cast<int>(std::ceil(length / step));
    for (int i = 0; i < steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      poses.push_back(pose_at(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), yaw, d));
    }
    const double angle = M_PI / 2 + d.spin_deg * M_PI / 180.0;
    const double target = yaw + angle;
    const int turns = static_cast<int>(std::ceil(angle / turn));
    for (int i = 0; i < turns; ++i)
      poses.push_back(pose_at(b[0], b[1], yaw + (target - yaw) * i / turns, d));
    yaw = target;
  }
  poses.push_back(pose_at(corners[0][0], corners[0][1], yaw, d));
  return poses;
}

Pose3 pose_between(const std::vector<Pose3>& poses, double at) {
  if (poses.size() == 1 && at == 0) return poses[0];
  if (poses.size() < 2) throw std::invalid_argument("pose_between: fewer than two poses");
  const double last = static_cast<double>(poses.size() - 2);
  const auto i = static_cast<std::size_t>(std::clamp(std::floor(at), 0.0, last));
  return interpolate(poses[i], poses[i + 1], at - static_cast<double>(i));
}

}  // namespace esoc::sim
