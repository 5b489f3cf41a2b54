#include "ros2/messages.hpp"

#include "ros2/cdr.hpp"

namespace esoc::ros2 {
namespace {

void read_header(CdrReader& r, Header& h) {
  h.sec = r.read<std::int32_t>("header.stamp.sec");
  h.nanosec = r.read<std::uint32_t>("header.stamp.nanosec");
  h.frame_id = r.string("header.frame_id");
}

void read_point(CdrReader& r, PoseValues& p, const char* x, const char* y, const char* z) {
  p.x = r.read<double>(x);
  p.y = r.read<double>(y);
  p.z = r.read<double>(z);
}

void read_quaternion(CdrReader& r, PoseValues& p, const std::string& field) {
  p.qx = r.read<double>((field + ".x").c_str());
  p.qy = r.read<double>((field + ".y").c_str());
  p.qz = r.read<double>((field + ".z").c_str());
  p.qw = r.read<double>((field + ".w").c_str());
}

void skip_doubles(CdrReader& r, int n, const char* field) {
  for (int i = 0; i < n; ++i) r.read<double>(field);
}

}  // namespace

Cloud decode_cloud(const std::uint8_t* data, std::size_t size, Header& header) {
  CdrReader r(data, size);
  Cloud c;
  read_header(r, header);
  c.header = header;
  CloudLayout& l = c.layout;
  l.height = r.read<std::uint32_t>("height");
  l.width = r.read<std::uint32_t>("width");
  // A PointField is at least a string's count and NUL, offset, datatype, count.
  const std::uint32_t fields = r.sequence("fields", 13);
  l.fields.resize(fields);
  for (CloudField& f : l.fields) {
    f.name = r.string("fields[].name");
    f.offset = r.read<std::uint32_t>("fields[].offset");
    f.datatype = r.read<std::uint8_t>("fields[].datatype");
    f.count = r.read<std::uint32_t>("fields[].count");
  }
  l.is_bigendian = r.boolean("is_bigendian");
  l.point_step = r.read<std::uint32_t>("point_step");
  l.row_step = r.read<std::uint32_t>("row_step");
  c.size = r.sequence("data", 1);
  c.data = r.bytes("data", c.size);
  r.boolean("is_dense");
  return c;
}

Odometry decode_odometry(const std::uint8_t* data, std::size_t size, Header& header) {
  CdrReader r(data, size);
  Odometry o;
  read_header(r, header);
  o.header = header;
  o.child_frame_id = r.string("child_frame_id");
  read_point(r, o.pose, "pose.pose.position.x", "pose.pose.position.y", "pose.pose.position.z");
  read_quaternion(r, o.pose, "pose.pose.orientation");
  skip_doubles(r, 36, "pose.covariance");
  skip_doubles(r, 6, "twist.twist");
  skip_doubles(r, 36, "twist.covariance");
  return o;
}

Imu decode_imu(const std::uint8_t* data, std::size_t size, Header& header) {
  CdrReader r(data, size);
  Imu m;
  read_header(r, header);
  m.header = header;
  read_quaternion(r, m.orientation, "orientation");
  skip_doubles(r, 9, "orientation_covariance");
  skip_doubles(r, 3, "angular_velocity");
  skip_doubles(r, 9, "angular_velocity_covariance");
  skip_doubles(r, 3, "linear_acceleration");
  skip_doubles(r, 9, "linear_acceleration_covariance");
  return m;
}

std::vector<Transform> decode_tf(const std::uint8_t* data, std::size_t size, Header& header) {
  CdrReader r(data, size);
  // A TransformStamped is at least a header (8 + 4), a child (4) and 7 doubles.
  const std::uint32_t n = r.sequence("transforms", 72);
  std::vector<Transform> ts(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Transform& t = ts[i];
    read_header(r, t.header);
    if (i == 0) header = t.header;
    t.child_frame_id = r.string("transforms[].child_frame_id");
    read_point(r, t.transform, "transforms[].transform.translation.x", "transforms[].transform.translation.y",
               "transforms[].transform.translation.z");
    read_quaternion(r, t.transform, "transforms[].transform.rotation");
  }
  return ts;
}

}  // namespace esoc::ros2
