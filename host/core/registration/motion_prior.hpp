// Where the next scan should be, before registration looks: the last
// keyframe's registered pose (the last scan the gate triggered on) moved by
// the odometry's motion since that keyframe, or, without odometry, the last
// scan-to-scan motion's x, y and yaw again (constant velocity on the
// ground). The first scan starts at its odometry pose, or at the origin. An
// odometry step longer than `jump_m`, and faster than the platform's
// plausible speed where the scans' times tell (a wheel odometry reset, a
// driver restart), is not motion: that scan is predicted as if it had no
// odometry, and the odometry is counted from it on. With planar drift (a ground
// robot's odometry) the prior keeps the odometry's height, roll and pitch:
// of the correction that maps the odometry onto the last keyframe's
// registered pose, only x, y and yaw carry on.
//
// Between keyframes the map does not change, and a skipped scan's
// registration is a measurement against the same map as the next one's:
// chained into the next prior, each one's noise would add to the pose (a
// random walk where the geometry is weak), while odometry over a few scans
// is accurate.
#pragma once

#include <limits>
#include <optional>

#include "core/params.hpp"
#include "core/pose.hpp"

namespace esoc {

// What a prediction rests on: it sets how far registration searches and
// how much it trusts the prior where the geometry is weak.
enum class PriorSource {
  Odometry,  // the odometry's motion since the last keyframe
  Motion,    // the last scan-to-scan motion again (constant velocity)
  None,      // no motion known yet: the last pose itself
};

// A prediction: the pose, what it rests on, and whether the odometry's step
// was ignored as a jump.
struct Prior {
  Pose3 pose = Pose3::Identity();
  PriorSource source = PriorSource::None;
  bool odometry_jump = false;
  double dt_s = std::numeric_limits<double>::quiet_NaN();  // since the last scan; NaN when a time is unknown
  // An odometry prior's motion since the keyframe it counts from: its
  // error grows with both (a 3 % gyro scale on a 180-degree turn: 5.4 degrees).
  double travelled_m = 0, turned_rad = 0;
};

// Whether an odometry step of `step_m` over `dt_s` seconds (NaN: unknown)
// is motion the platform can make: within the jump bound, or within its
// plausible speed over that time. Otherwise a reset or a fault.
bool plausible_step(double step_m, double dt_s, const RegistrationParams& params);

class MotionPrior {
 public:
  explicit MotionPrior(const RegistrationParams& params)
      : params_(params), drift_(params.odometry_drift) {}
  // `time_s`: the scan's time (NaN: unknown), for Prior::dt_s.
  Prior predict(const std::optional<Pose3>& odometry, double time_s = std::numeric_limits<double>::quiet_NaN()) const;
  // The pose the scan was registered at, its odometry if any, and whether
  // the gate triggered on it.
  void update(const Pose3& registered, const std::optional<Pose3>& odometry, bool keyframe,
              double time_s = std::numeric_limits<double>::quiet_NaN());
  // The last scan's registered pose; none before the first.
  const std::optional<Pose3>& last() const { return last_; }

 private:
  // An odometry step, not a jump, for a scan at `time_s`.
  bool steps_from_last(const std::optional<Pose3>& odometry, double time_s) const;
  Prior predict_pose(const std::optional<Pose3>& odometry, double time_s) const;

  RegistrationParams params_;
  OdometryDrift drift_;
  std::optional<Pose3> last_, before_last_, last_odometry_;
  double last_time_s_ = std::numeric_limits<double>::quiet_NaN();
  // What the odometry's motion is counted from: set whenever last_odometry_ is.
  Pose3 anchor_ = Pose3::Identity(), anchor_odometry_ = Pose3::Identity();
};

}  // namespace esoc
