// The ROS messages esoc-lam reads, checked and converted to its own types:
// a PointCloud2's x, y, z (io/cloud_layout), an Odometry's pose, an IMU's
// heading, a header's stamp. Shared by the bag source and the live node, so
// both accept and refuse the same messages.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

#include "core/pose.hpp"

namespace esoc::ros1 {

// "TOPIC message N (stamp S.NNNNNNNNN)": how every error and log line names a message.
std::string message_name(const std::string& topic, std::size_t index, const ros::Time& stamp);

// The cloud's points, packed xyz in its frame; throws std::invalid_argument
// saying which field or size is wrong and what was expected.
// `times`: each point's time from the cloud's stamp, when it has them (else
// empty; io/cloud_layout).
void decode_cloud(const sensor_msgs::PointCloud2& cloud, std::vector<float>& xyz, std::vector<float>* times = nullptr);

// The pose (child frame in the header's frame); throws std::invalid_argument
// for a NaN or infinite value or a quaternion far from unit length.
Pose3 pose_of(const geometry_msgs::Pose& pose);
Pose3 pose_of(const geometry_msgs::Transform& transform);

// The orientation of an IMU message as a rotation (its heading is what the
// mapping takes, as the paper's rotation module does); throws like pose_of.
Pose3 orientation_of(const sensor_msgs::Imu& imu);

// The other way: a pose as a message's pose, transform or quaternion.
geometry_msgs::Pose pose_message(const Pose3& pose);
geometry_msgs::Transform transform_message(const Pose3& pose);
geometry_msgs::Quaternion quaternion_message(const Pose3& pose);

// A message to publish: packed xyz as float32 x, y, z.
sensor_msgs::PointCloud2 cloud_message(const std::vector<float>& xyz, const std_msgs::Header& header);

}  // namespace esoc::ros1
