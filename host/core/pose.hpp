// Poses: the LiDAR's full pose in the world and the planar odometry
// (x, y, yaw) the pipeline runs on (docs/semantics.md, "Frames and inputs").
#pragma once

#include <Eigen/Geometry>

#include "common/esoc_point.h"

namespace esoc {

using Pose3 = Eigen::Isometry3d;  // world_T_lidar

struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

// x = tx, y = ty, yaw = atan2(r10, r00): the heading of the LiDAR's x axis
// projected on the floor; the same yaw as the paper's IMU quaternion formula.
PlanarPose planar(const Pose3& pose);

// `pose` turned about the world's z axis so that its yaw (as planar) is
// `yaw`: the orientation from an IMU's heading, the rest from the odometry.
Pose3 with_yaw(const Pose3& pose, double yaw);

// The rotation of a roll, pitch and yaw (radians): about x, then y, then z,
// Rz(yaw) Ry(pitch) Rx(roll), as ROS's fixed-axis angles.
Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw);
// A pose at (x, y, z) turned by rotation_rpy.
Pose3 pose_xyz_rpy(double x, double y, double z, double roll, double pitch, double yaw);

// Angle wrapped to (-pi, pi].
double wrap_angle(double a);

// Relative motion from frame j to frame k, computed in double and handed to
// the map transform as four floats (semantics step 5).
esoc_motion relative_motion(const PlanarPose& j, const PlanarPose& k);

// The full rigid motion taking points of frame j into frame k (T_k^-1 T_j),
// in double, handed over as floats (6-DoF mode).
esoc_rigid relative_rigid(const Pose3& j, const Pose3& k);

// A pose as floats (rows of [R | t]), for the hash engine's world transform.
esoc_rigid rigid_of(const Pose3& pose);

}  // namespace esoc
