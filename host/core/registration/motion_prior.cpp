#include "core/registration/motion_prior.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace esoc {
namespace {

// The rotation made orthonormal again: a chain of compositions (constant
// velocity composes each pose with the last two) lets rounding grow, and
// Isometry3d::inverse() takes the transpose for the inverse.
Pose3 orthonormal(Pose3 pose) {
  pose.linear() = Eigen::Quaterniond(pose.linear()).normalized().toRotationMatrix();
  return pose;
}

// A transform's x, y and yaw alone. What registration cannot see (the
// height over a floor the scope cuts, say) it holds at the prior: a full
// constant velocity, or a keyframe's full correction, would carry such a
// direction's error on.
Pose3 planar_part(const Pose3& motion) {
  Pose3 out = Pose3::Identity();
  out.linear() = Eigen::AngleAxisd(std::atan2(motion(1, 0), motion(0, 0)), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(motion(0, 3), motion(1, 3), 0);
  return out;
}

}  // namespace

Prior MotionPrior::predict(const std::optional<Pose3>& odometry, double time_s) const {
  Prior p = predict_pose(odometry, time_s);
  p.dt_s = time_s - last_time_s_;  // NaN unless both are known
  if (p.source == PriorSource::Odometry && last_) {
    const Pose3 since = anchor_odometry_.inverse() * *odometry;
    p.travelled_m = since.translation().norm();
    p.turned_rad = Eigen::AngleAxisd(since.linear()).angle();
  }
  return p;
}

Prior MotionPrior::predict_pose(const std::optional<Pose3>& odometry, double time_s) const {
  if (!last_) {
    if (odometry) return {*odometry, PriorSource::Odometry, false};
    return {Pose3::Identity(), PriorSource::None, false};
  }
  bool jumped = false;
  if (odometry && last_odometry_) {
    if (steps_from_last(odometry, time_s)) {
      if (drift_ == OdometryDrift::Planar)
        return {orthonormal(planar_part(anchor_ * anchor_odometry_.inverse()) * *odometry), PriorSource::Odometry, false};
      return {orthonormal(anchor_ * (anchor_odometry_.inverse() * *odometry)), PriorSource::Odometry, false};
    }
    jumped = true;
  }
  if (before_last_) return {orthonormal(*last_ * planar_part(before_last_->inverse() * *last_)), PriorSource::Motion, jumped};
  return {*last_, PriorSource::None, jumped};
}

bool plausible_step(double step_m, double dt_s, const RegistrationParams& params) {
  return step_m <= params.odometry_jump_m || (dt_s > 0 && step_m <= params.max_speed_mps * dt_s);
}

bool MotionPrior::steps_from_last(const std::optional<Pose3>& odometry, double time_s) const {
  if (!odometry || !last_odometry_) return false;
  // The time since the last scan: NaN unless both are known.
  return plausible_step((last_odometry_->inverse() * *odometry).translation().norm(), time_s - last_time_s_, params_);
}

void MotionPrior::update(const Pose3& registered, const std::optional<Pose3>& odometry, bool keyframe, double time_s) {
  // Where the odometry's chain from the anchor breaks (no odometry, or a
  // jump) it starts again at this scan.
  if (odometry && (keyframe || !steps_from_last(odometry, time_s))) {
    anchor_ = registered;
    anchor_odometry_ = *odometry;
  }
  before_last_ = last_;
  last_ = registered;
  last_odometry_ = odometry;
  last_time_s_ = time_s;
}

}  // namespace esoc
