#include "eval/camera_truth.hpp"

namespace esoc::eval {

std::vector<Pose3> lidar_truth(const std::vector<Pose3>& camera_truth, const Pose3& camera_from_lidar) {
  std::vector<Pose3> out;
  out.reserve(camera_truth.size());
  for (const Pose3& t : camera_truth) out.push_back(camera_from_lidar.inverse() * t * camera_from_lidar);
  return out;
}

}  // namespace esoc::eval
