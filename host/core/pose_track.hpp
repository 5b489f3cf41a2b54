// Stamped poses (an odometry or IMU stream) and the pose at any time between
// two of them: the scans of a bag or a live topic are stamped on their own
// clock, between odometry messages, so each scan's pose is interpolated
// between the two that bracket it (translation linearly, rotation by
// spherical interpolation), never taken from the nearest.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

#include "core/pose.hpp"

namespace esoc {

class PoseTrack {
 public:
  // Appends `pose` at `time`; false (and not added) unless `time` is after the
  // last pose's.
  bool add(double time, const Pose3& pose);

  // The pose at `time`: a pose's own at its stamp, else interpolated between
  // the two that bracket it; nothing outside the track.
  std::optional<Pose3> at(double time) const;

  // Forgets the poses no longer needed for times at or after `time` (keeps
  // the one bracketing it from below), so a live track stays bounded.
  void forget_before(double time);

  std::size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  double first_time() const { return poses_.front().first; }
  double last_time() const { return poses_.back().first; }

 private:
  std::deque<std::pair<double, Pose3>> poses_;
};

// The pose interpolated between `a` (s = 0) and `b` (s = 1).
Pose3 interpolate(const Pose3& a, const Pose3& b, double s);

}  // namespace esoc
