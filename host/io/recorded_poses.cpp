#include "io/recorded_poses.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace esoc {
namespace {

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw std::invalid_argument(field + " is " + std::to_string(v) + ", expected a finite number");
}

}  // namespace

Pose3 checked_rotation(double qx, double qy, double qz, double qw, const char* field) {
  const std::string f(field);
  require_finite(qx, f + ".x");
  require_finite(qy, f + ".y");
  require_finite(qz, f + ".z");
  require_finite(qw, f + ".w");
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  if (std::fabs(q.norm() - 1) > 1e-3)
    throw std::invalid_argument(f + " has norm " + std::to_string(q.norm()) + ", expected a unit quaternion");
  Pose3 p = Pose3::Identity();
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

Pose3 checked_pose(double x, double y, double z, double qx, double qy, double qz, double qw,
                   const char* position_field, const char* rotation_field) {
  Pose3 p = checked_rotation(qx, qy, qz, qw, rotation_field);
  const std::string f(position_field);
  require_finite(x, f + ".x");
  require_finite(y, f + ".y");
  require_finite(z, f + ".z");
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

RecordedPoses::RecordedPoses(std::optional<Pose3> mount, bool odometry, bool imu, std::string frames_from)
    : given_(std::move(mount)), has_odometry_(odometry), has_imu_(imu), frames_from_(std::move(frames_from)) {}

std::optional<Pose3> RecordedPoses::find_mount(const std::string& cloud_frame, std::string* how) const {
  std::string from;
  std::optional<Pose3> m;
  if (given_) {
    m = given_;
    from = "given";
  } else if (cloud_frame == base_frame) {
    m = Pose3::Identity();
    from = "the cloud's frame is the odometry's";
  } else if ((m = frames.find(base_frame, cloud_frame))) {
    from = frames_from_ + " " + base_frame + " -> " + cloud_frame;
  }
  if (m && how) *how = from;
  return m;
}

bool RecordedPoses::mount_known(const std::string& cloud_frame) const {
  // The odometry's child frame is known from its first message on.
  return mount_ || given_ || (!odometry.empty() && find_mount(cloud_frame, nullptr));
}

std::optional<Pose3> RecordedPoses::at(double time, const std::string& cloud_frame, const std::string& name) {
  if (!has_odometry_) return std::nullopt;
  if (!mount_) {
    mount_ = find_mount(cloud_frame, &mount_from_);
    if (!mount_)
      throw std::runtime_error(name + ": no " + frames_from_ + " transform from " + base_frame +
                               " (the odometry's child) to " + cloud_frame + " (the cloud's frame): give --lidar-mount");
  }
  std::optional<Pose3> base = odometry.at(time);
  if (base && has_imu_) {
    const std::optional<Pose3> heading = imu.at(time);
    base = heading ? std::optional<Pose3>(with_yaw(*base, planar(*heading).yaw)) : std::nullopt;
  }
  if (!base) return std::nullopt;
  return *base * *mount_;
}

}  // namespace esoc
