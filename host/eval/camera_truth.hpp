// A ground truth given for another sensor on the same rigid body (KITTI's
// poses are its left camera's): the LiDAR's own, Tr^-1 T Tr, which starts
// in the LiDAR's frame at the first pose.
#pragma once

#include <vector>

#include "core/pose.hpp"

namespace esoc::eval {

// `camera_from_lidar`: Tr, the LiDAR's points in the camera's frame (KITTI
// calib.txt's Tr line).
std::vector<Pose3> lidar_truth(const std::vector<Pose3>& camera_truth, const Pose3& camera_from_lidar);

}  // namespace esoc::eval
