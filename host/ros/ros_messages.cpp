#include "ros/ros_messages.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "io/cloud_layout.hpp"

namespace esoc::ros1 {
namespace {

void require_finite(double v, const char* field) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(field) + " is " + std::to_string(v) + ", expected a finite number");
}

Eigen::Quaterniond quaternion_of(const geometry_msgs::Quaternion& q, const char* field) {
  const std::string f(field);
  require_finite(q.x, (f + ".x").c_str());
  require_finite(q.y, (f + ".y").c_str());
  require_finite(q.z, (f + ".z").c_str());
  require_finite(q.w, (f + ".w").c_str());
  const Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  // Publishers round, so a small deviation is normalised; a large one is a bug upstream.
  if (std::fabs(e.norm() - 1) > 1e-3)
    throw std::invalid_argument(f + " has norm " + std::to_string(e.norm()) + ", expected a unit quaternion");
  return e.normalized();
}

Pose3 pose_from(double x, double y, double z, const Eigen::Quaterniond& q, const char* field) {
  const std::string f(field);
  require_finite(x, (f + ".x").c_str());
  require_finite(y, (f + ".y").c_str());
  require_finite(z, (f + ".z").c_str());
  Pose3 p = Pose3::Identity();
  p.linear() = q.toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

}  // namespace

std::string message_name(const std::string& topic, std::size_t index, const ros::Time& stamp) {
  char s[48];
  std::snprintf(s, sizeof(s), "%u.%09u", stamp.sec, stamp.nsec);
  return topic + " message " + std::to_string(index) + " (stamp " + s + ")";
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

Pose3 pose_of(const geometry_msgs::Pose& pose) {
  return pose_from(pose.position.x, pose.position.y, pose.position.z, quaternion_of(pose.orientation, "orientation"),
                   "position");
}

Pose3 pose_of(const geometry_msgs::Transform& t) {
  return pose_from(t.translation.x, t.translation.y, t.translation.z, quaternion_of(t.rotation, "rotation"),
                   "translation");
}

Pose3 orientation_of(const sensor_msgs::Imu& imu) {
  Pose3 p = Pose3::Identity();
  p.linear() = quaternion_of(imu.orientation, "orientation").toRotationMatrix();
  return p;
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
