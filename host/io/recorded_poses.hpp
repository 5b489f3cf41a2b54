// The poses of a recording's scans (a ROS 1 bag's or a rosbag2's): the
// robot's odometry and, given one, the IMU's heading, each interpolated at
// the cloud's stamp (core/pose_track), through the LiDAR's mounting on the
// robot (REP 105: odom -> base_link -> the cloud's frame, from the
// recording's static transforms or given). The messages' values are
// checked on the way in.
#pragma once

#include <optional>
#include <string>

#include "core/frame_tree.hpp"
#include "core/pose.hpp"
#include "core/pose_track.hpp"

namespace esoc {

// A position and a quaternion as a pose; throws std::invalid_argument naming
// the field for a NaN or infinite value or a quaternion far from unit length
// (a small deviation, a publisher's rounding, is normalised).
Pose3 checked_pose(double x, double y, double z, double qx, double qy, double qz, double qw,
                   const char* position_field, const char* rotation_field);
Pose3 checked_rotation(double qx, double qy, double qz, double qw, const char* field);

class RecordedPoses {
 public:
  // `mount`: base_T_lidar as given, else from `frames`; `frames_from` names
  // where they came from in messages ("/tf_static").
  RecordedPoses(std::optional<Pose3> mount, bool odometry, bool imu, std::string frames_from);

  PoseTrack odometry, imu;
  FrameTree frames;
  std::string base_frame;  // the odometry's child frame

  // The LiDAR's pose in odom at `time` for a cloud in `cloud_frame`; nothing
  // when the odometry (or IMU) does not bracket it, or without odometry.
  // The mount is resolved at the first call; throws naming `name` when the
  // frames do not link the cloud's frame to the odometry's child.
  std::optional<Pose3> at(double time, const std::string& cloud_frame, const std::string& name);

  // Whether at() can resolve the mount for a cloud in `cloud_frame` from
  // what it holds now (given, the odometry's own frame, or linked by `frames`).
  bool mount_known(const std::string& cloud_frame) const;

  bool has_odometry() const { return has_odometry_; }
  bool has_imu() const { return has_imu_; }
  const std::string& mount_from() const { return mount_from_; }  // empty before the first cloud

 private:
  // The mount for a cloud in `cloud_frame` from what is held now, and how
  // it was found (into `how`, when given); nothing when it cannot be.
  std::optional<Pose3> find_mount(const std::string& cloud_frame, std::string* how) const;

  std::optional<Pose3> given_;
  bool has_odometry_, has_imu_;
  std::string frames_from_;
  std::optional<Pose3> mount_;
  std::string mount_from_;
};

}  // namespace esoc
