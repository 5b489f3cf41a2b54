#include "core/pose_track.hpp"

#include <algorithm>

namespace esoc {

Pose3 interpolate(const Pose3& a, const Pose3& b, double s) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Pose3 p = Pose3::Identity();
  p.linear() = qa.slerp(s, qb).normalized().toRotationMatrix();
  p.translation() = (1 - s) * a.translation() + s * b.translation();
  return p;
}

bool PoseTrack::add(double time, const Pose3& pose) {
  if (!poses_.empty() && !(time > poses_.back().first)) return false;
  poses_.emplace_back(time, pose);
  return true;
}

std::optional<Pose3> PoseTrack::at(double time) const {
  // The first pose after `time`; the one before it brackets from below.
  const auto after = std::upper_bound(poses_.begin(), poses_.end(), time,
                                      [](double t, const auto& p) { return t < p.first; });
  if (after == poses_.begin()) return std::nullopt;
  const auto& below = *(after - 1);
  if (below.first == time) return below.second;
  if (after == poses_.end()) return std::nullopt;
  const double s = (time - below.first) / (after->first - below.first);
  return interpolate(below.second, after->second, s);
}

void PoseTrack::forget_before(double time) {
  while (poses_.size() > 1 && poses_[1].first <= time) poses_.pop_front();
}

}  // namespace esoc
