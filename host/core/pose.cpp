#include "core/pose.hpp"

#include <cmath>

namespace esoc {

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Pose3 pose_xyz_rpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose3 p = Pose3::Identity();
  p.linear() = rotation_rpy(roll, pitch, yaw);
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

PlanarPose planar(const Pose3& pose) {
  const auto& r = pose.linear();
  return {pose.translation().x(), pose.translation().y(), std::atan2(r(1, 0), r(0, 0))};
}

Pose3 with_yaw(const Pose3& pose, double yaw) {
  Pose3 p = pose;
  p.linear() = Eigen::AngleAxisd(wrap_angle(yaw - planar(pose).yaw), Eigen::Vector3d::UnitZ()) * pose.linear();
  return p;
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

esoc_motion relative_motion(const PlanarPose& j, const PlanarPose& k) {
  const double theta = wrap_angle(k.yaw - j.yaw);
  const double wx = k.x - j.x, wy = k.y - j.y;
  const double c = std::cos(j.yaw), s = std::sin(j.yaw);
  esoc_motion m;
  m.diff_x = static_cast<float>(c * wx + s * wy);  // R(-yaw_j) (x_k - x_j)
  m.diff_y = static_cast<float>(-s * wx + c * wy);
  m.sin_theta = static_cast<float>(std::sin(theta));
  m.cos_theta = static_cast<float>(std::cos(theta));
  return m;
}

esoc_rigid rigid_of(const Pose3& pose) {
  const Eigen::Matrix<double, 3, 4> m = pose.matrix().topRows<3>();
  auto f = [&](int r, int c) { return static_cast<float>(m(r, c)); };
  return {f(0, 0), f(0, 1), f(0, 2), f(0, 3), f(1, 0), f(1, 1), f(1, 2), f(1, 3), f(2, 0), f(2, 1), f(2, 2), f(2, 3)};
}

esoc_rigid relative_rigid(const Pose3& j, const Pose3& k) { return rigid_of(k.inverse() * j); }

}  // namespace esoc
