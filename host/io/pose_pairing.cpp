#include "pose_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace esoc {

const PoseEntry& pose_by_index(const PoseFile& poses, unsigned long long number, const std::string& scan) {
  if (number >= poses.poses.size())
    throw std::runtime_error(scan + ": needs pose " + std::to_string(number) + " but " + poses.path + " has only " +
                             std::to_string(poses.poses.size()) + " poses");
  return poses.poses[number];
}

const PoseEntry& pose_by_time(const PoseFile& poses, double time, double tolerance_s, const std::string& scan) {
  const auto best = std::min_element(poses.poses.begin(), poses.poses.end(), [&](const auto& a, const auto& b) {
    return std::fabs(a.time - time) < std::fabs(b.time - time);
  });
  if (best == poses.poses.end() || std::fabs(best->time - time) > tolerance_s)
    throw std::runtime_error(scan + ": no pose in " + poses.path + " within " + std::to_string(tolerance_s) +
                             " s of its time " + std::to_string(time) +
                             (best == poses.poses.end() ? std::string() : " (nearest: line " + std::to_string(best->line) + ")"));
  return *best;
}

}  // namespace esoc
