#include "motion_prior.hpp"

namespace esoc {

Pose3 MotionPrior::predict(const std::optional<Pose3>& odometry) const {
  if (!last_) return odometry ? *odometry : Pose3::Identity();
  if (odometry && last_odometry_) return *last_ * (last_odometry_->inverse() * *odometry);
  if (before_last_) return *last_ * (before_last_->inverse() * *last_);
  return *last_;
}

void MotionPrior::update(const Pose3& registered, const std::optional<Pose3>& odometry) {
  before_last_ = last_;
  last_ = registered;
  last_odometry_ = odometry;
}

}  // namespace esoc
