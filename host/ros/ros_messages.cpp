#include "ros/ros_messages.hpp"

#include <cstring>
#include <stdexcept>

#include "io/cloud_layout.hpp"
#include "io/recorded_poses.hpp"
#include "io/recorded_topics.hpp"

namespace esoc::ros1 {

std::string message_name(const std::string& topic, std::size_t index, const ros::Time& stamp) {
  return esoc::message_name(topic, index, stamp.sec, stamp.nsec);
}

void decode_cloud(const sensor_msgs::PointCloud2& cloud, std::vector<float>& xyz, std::vector<float>* times) {
  CloudLayout layout;
  layout.height = cloud.height;
  layout.width = cloud.width;
  layout.point_step = cloud.point_step;
  layout.row_step = cloud.row_step;
  layout.is_bigendian = cloud.is_bigendian;
  for (const auto& f : cloud.fields) layout.fields.push_back({f.name, f.offset, f.datatype, f.count});
  decode_xyz(layout, cloud.data.data(), cloud.data.size(), xyz);
  if (times) decode_point_times(layout, cloud.data.data(), cloud.header.stamp.toSec(), *times);
}

Pose3 pose_of(const geometry_msgs::Pose& p) {
  const auto& q = p.orientation;
  return checked_pose(p.position.x, p.position.y, p.position.z, q.x, q.y, q.z, q.w, "position", "orientation");
}

Pose3 pose_of(const geometry_msgs::Transform& t) {
  const auto& q = t.rotation;
  return checked_pose(t.translation.x, t.translation.y, t.translation.z, q.x, q.y, q.z, q.w, "translation", "rotation");
}

Pose3 orientation_of(const sensor_msgs::Imu& imu) {
  const auto& q = imu.orientation;
  return checked_rotation(q.x, q.y, q.z, q.w, "orientation");
}

geometry_msgs::Quaternion quaternion_message(const Pose3& pose) {
  const Eigen::Quaterniond q(pose.linear());
  geometry_msgs::Quaternion m;
  m.x = q.x(), m.y = q.y(), m.z = q.z(), m.w = q.w();
  return m;
}

geometry_msgs::Pose pose_message(const Pose3& pose) {
  geometry_msgs::Pose m;
  m.position.x = pose.translation().x();
  m.position.y = pose.translation().y();
  m.position.z = pose.translation().z();
  m.orientation = quaternion_message(pose);
  return m;
}

geometry_msgs::Transform transform_message(const Pose3& pose) {
  geometry_msgs::Transform m;
  m.translation.x = pose.translation().x();
  m.translation.y = pose.translation().y();
  m.translation.z = pose.translation().z();
  m.rotation = quaternion_message(pose);
  return m;
}

sensor_msgs::PointCloud2 cloud_message(const std::vector<float>& xyz, const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 m;
  m.header = header;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(xyz.size() / 3);
  for (const char* name : {"x", "y", "z"}) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = static_cast<std::uint32_t>(4 * m.fields.size());
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.is_bigendian = false;
  m.point_step = 12;
  m.row_step = 12 * m.width;
  m.is_dense = true;
  m.data.resize(xyz.size() * sizeof(float));
  if (!xyz.empty()) std::memcpy(m.data.data(), xyz.data(), m.data.size());
  return m;
}

}  // namespace esoc::ros1
