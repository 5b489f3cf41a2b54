// Where the next scan should be, before registration looks: the last
// registered pose moved by the odometry's motion since the last scan, or,
// without odometry, by the last scan-to-scan motion's x, y and yaw again
// (constant velocity on the ground). The first scan starts at its odometry
// pose, or at the origin. An odometry step longer than `jump_m` (a wheel
// odometry reset, a driver restart) is not motion: that scan is predicted
// as if it had no odometry, and the next steps from its odometry on.
#pragma once

#include <optional>

#include "pose.hpp"

namespace esoc {

// What a prediction rests on: it sets how far registration searches and
// how much it trusts the prior where the geometry is weak.
enum class PriorSource {
  Odometry,  // the odometry's motion since the last scan
  Motion,    // the last scan-to-scan motion again (constant velocity)
  None,      // no motion known yet: the last pose itself
};

class MotionPrior {
 public:
  explicit MotionPrior(double jump_m) : jump_m_(jump_m) {}
  // `jumped` (optional) says whether the odometry's step was ignored;
  // `source` (optional) what the prediction rests on.
  Pose3 predict(const std::optional<Pose3>& odometry, bool* jumped = nullptr, PriorSource* source = nullptr) const;
  // The pose the scan was registered at, and its odometry if any.
  void update(const Pose3& registered, const std::optional<Pose3>& odometry);

 private:
  double jump_m_;
  std::optional<Pose3> last_, before_last_, last_odometry_;
};

}  // namespace esoc
