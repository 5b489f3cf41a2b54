#include "bag_writer.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include "ros/ros_messages.hpp"
#include "io/sequence.hpp"

namespace esoc::test {
namespace {

void put(std::vector<std::uint8_t>& data, std::size_t at, const void* value, std::size_t bytes, bool big_endian) {
  std::memcpy(&data[at], value, bytes);
  if (big_endian) std::reverse(data.begin() + at, data.begin() + at + bytes);
}

sensor_msgs::PointCloud2 cloud_of(const BagScan& s, const BagWriting& w, std::uint32_t seq) {
  sensor_msgs::PointCloud2 c;
  c.header.stamp.fromSec(s.time);
  c.header.seq = seq;
  c.header.frame_id = "rslidar";
  const std::uint32_t n = static_cast<std::uint32_t>(s.xyz.size() / 3), coord = w.float64 ? 8 : 4;
  std::uint32_t at = 0;
  auto field = [&](const char* name, std::uint8_t type, std::uint32_t bytes) {
    sensor_msgs::PointField f;
    f.name = name, f.offset = at, f.datatype = type, f.count = 1;
    c.fields.push_back(f);
    at += bytes;
  };
  if (w.extra_fields) field("intensity", sensor_msgs::PointField::FLOAT32, 4);
  const std::uint8_t type = w.float64 ? sensor_msgs::PointField::FLOAT64 : sensor_msgs::PointField::FLOAT32;
  field("x", type, coord), field("y", type, coord), field("z", type, coord);
  if (w.extra_fields) field("ring", sensor_msgs::PointField::UINT16, 2);
  c.point_step = at;
  c.height = w.organised && n % 2 == 0 ? 2 : 1;
  c.width = n / c.height;
  c.row_step = c.width * c.point_step + (w.organised ? 6 : 0);
  c.is_bigendian = w.big_endian;
  c.is_dense = false;
  c.data.assign(std::size_t(c.row_step) * c.height, 0xAB);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::size_t base = std::size_t(i / c.width) * c.row_step + std::size_t(i % c.width) * c.point_step;
    const std::size_t x = base + (w.extra_fields ? 4 : 0);
    for (int k = 0; k < 3; ++k) {
      const float f = s.xyz[3 * i + k];
      const double d = f;
      if (w.float64) put(c.data, x + 8 * k, &d, 8, w.big_endian);
      else put(c.data, x + 4 * k, &f, 4, w.big_endian);
    }
    if (w.extra_fields) {
      const float intensity = 7;
      const std::uint16_t ring = static_cast<std::uint16_t>(i % 16);
      put(c.data, base, &intensity, 4, w.big_endian);
      put(c.data, x + 3 * coord, &ring, 2, w.big_endian);
    }
  }
  return c;
}

}  // namespace

Pose3 pose_between_scans(const std::vector<BagScan>& scans, double time) {
  if (time <= scans.front().time) return scans.front().pose;
  if (time >= scans.back().time) return scans.back().pose;
  std::size_t k = 0;
  while (scans[k + 1].time < time) ++k;
  const BagScan &a = scans[k], &b = scans[k + 1];
  if (time == b.time) return b.pose;
  const double s = (time - a.time) / (b.time - a.time);
  const double yaw_a = planar(a.pose).yaw, turn = wrap_angle(planar(b.pose).yaw - yaw_a);
  Pose3 p = a.pose;
  p.linear() = Eigen::AngleAxisd(s * turn, Eigen::Vector3d::UnitZ()) * a.pose.linear();
  p.translation() = a.pose.translation() + s * (b.pose.translation() - a.pose.translation());
  return p;
}

void write_bag(const std::string& path, const std::vector<BagScan>& scans, const BagWriting& w) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (w.compression == "bz2") bag.setCompression(rosbag::compression::BZ2);
  else if (w.compression == "lz4") bag.setCompression(rosbag::compression::LZ4);
  else if (w.compression != "none") throw std::invalid_argument("compression " + w.compression + ": none, bz2 or lz4");
  const ros::Time start = ros::Time().fromSec(scans.front().time - 1);
  tf2_msgs::TFMessage tf;
  geometry_msgs::TransformStamped mount;
  mount.header.stamp = start;
  mount.header.frame_id = "base_link";
  mount.child_frame_id = "rslidar";
  mount.transform = ros1::transform_message(w.mount);
  tf.transforms.push_back(mount);
  bag.write("/tf_static", start, tf);

  std::vector<double> odom_times;
  if (w.odom_rate_hz == 0) {
    for (const BagScan& s : scans) odom_times.push_back(s.time);
  } else {
    for (double t = scans.front().time - w.odom_offset_s; t < scans.back().time + 2 / w.odom_rate_hz;
         t += 1 / w.odom_rate_hz)
      odom_times.push_back(t);
  }
  // Interleaved by stamp, as a recorder writes them.
  std::size_t o = 0;
  const Pose3 base_T_lidar_inv = w.mount.inverse();
  auto write_odometry = [&](double t) {
    if (t < w.odom_begin || t > w.odom_end) return;
    Pose3 lidar = pose_between_scans(scans, t);
    const double bias = w.odom_yaw_bias_deg_per_s * M_PI / 180 * (t - scans.front().time);
    const Pose3 truth = lidar * base_T_lidar_inv;
    Pose3 base = truth;
    base.linear() = Eigen::AngleAxisd(bias, Eigen::Vector3d::UnitZ()) * truth.linear();
    nav_msgs::Odometry m;
    m.header.stamp.fromSec(t);
    m.header.frame_id = "odom";
    m.child_frame_id = "base_link";
    m.pose.pose = ros1::pose_message(base);
    bag.write(w.odom_topic, m.header.stamp, m);
    if (w.imu) {
      sensor_msgs::Imu imu;
      imu.header = m.header;
      imu.header.frame_id = "base_link";
      imu.orientation = ros1::quaternion_message(truth);
      bag.write(w.imu_topic, imu.header.stamp, imu);
    }
  };
  for (std::size_t i = 0; i < scans.size(); ++i) {
    while (o < odom_times.size() && odom_times[o] <= scans[i].time) write_odometry(odom_times[o++]);
    sensor_msgs::PointCloud2 c = cloud_of(scans[i], w, static_cast<std::uint32_t>(i));
    if (w.edit_cloud) w.edit_cloud(i, c);
    bag.write(w.cloud_topic, ros::Time().fromSec(scans[i].time), c);
  }
  while (o < odom_times.size()) write_odometry(odom_times[o++]);
}

std::vector<BagScan> scans_of_folder(const std::string& dir, double t0) {
  const Sequence seq = Sequence::open(dir);
  std::vector<BagScan> out;
  for (std::size_t i = 0; i < seq.size(); ++i) out.push_back({t0 + seq.scan(i).time, seq.load(i), seq.scan(i).pose});
  return out;
}

}  // namespace esoc::test
