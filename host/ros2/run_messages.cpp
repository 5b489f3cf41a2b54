#include "ros2/run_messages.hpp"

#include <cmath>
#include <algorithm>
#include <map>
#include <stdexcept>

#include "ros2/cdr.hpp"

namespace esoc::ros2 {
namespace {

// The definitions the five messages are made of.
const std::map<std::string, std::string>& definitions() {
  static const std::map<std::string, std::string> d = {
      {"std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"},
      {"builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"},
      {"sensor_msgs/PointField",
       "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
       "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n"},
      {"sensor_msgs/PointCloud2",
       "std_msgs/Header header\nuint32 height\nuint32 width\nsensor_msgs/PointField[] fields\nbool is_bigendian\n"
       "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n"},
      {"geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"},
      {"geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"},
      {"geometry_msgs/PoseStamped", "std_msgs/Header header\ngeometry_msgs/Pose pose\n"},
      {"nav_msgs/Path", "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n"},
      {"geometry_msgs/Transform", "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n"},
      {"geometry_msgs/TransformStamped",
       "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n"},
      {"tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"},
      {"diagnostic_msgs/KeyValue", "string key\nstring value\n"},
      {"diagnostic_msgs/DiagnosticStatus",
       "byte OK=0\nbyte WARN=1\nbyte ERROR=2\nbyte STALE=3\nbyte level\nstring name\nstring message\n"
       "string hardware_id\ndiagnostic_msgs/KeyValue[] values\n"},
      {"diagnostic_msgs/DiagnosticArray", "std_msgs/Header header\ndiagnostic_msgs/DiagnosticStatus[] status\n"},
  };
  return d;
}

// The types `text` uses ("pkg/Name" words), in order of first use.
void uses(const std::string& text, std::vector<std::string>& out) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    std::string type = text.substr(at, text.find(' ', at) - at);
    at = end + 1;
    if (const auto b = type.find('['); b != std::string::npos) type.resize(b);
    if (type.find('/') == std::string::npos) continue;
    if (std::find(out.begin(), out.end(), type) != out.end()) continue;
    out.push_back(type);
    uses(definitions().at(type), out);
  }
}

void header(CdrWriter& w, Stamp s, const std::string& frame) {
  w.write(s.sec);
  w.write(s.nanosec);
  w.string(frame);
}

void pose(CdrWriter& w, const Pose3& p) {
  const Eigen::Quaterniond q(p.linear());
  for (const double v : {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()})
    w.write(v);
}

}  // namespace

Stamp stamp_of(double seconds) {
  const double whole = std::floor(seconds);
  Stamp s{static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(std::llround((seconds - whole) * 1e9))};
  if (s.nanosec >= 1000000000u) {
    ++s.sec;
    s.nanosec -= 1000000000u;
  }
  return s;
}

std::string schema_text(const std::string& type) {
  // "sensor_msgs/msg/PointCloud2" is "sensor_msgs/PointCloud2" inside definitions.
  std::string name = type;
  if (const auto m = name.find("/msg/"); m != std::string::npos) name.erase(m, 4);
  const auto main = definitions().find(name);
  if (main == definitions().end()) throw std::invalid_argument("no schema for " + type);
  std::string text = main->second;
  std::vector<std::string> deps;
  uses(main->second, deps);
  for (const std::string& d : deps)
    text += "================================================================================\nMSG: " + d + "\n" +
            definitions().at(d);
  return text;
}

std::vector<std::uint8_t> cloud_cdr(const std::vector<float>& xyz, Stamp stamp, const std::string& frame) {
  CdrWriter w;
  header(w, stamp, frame);
  const auto n = static_cast<std::uint32_t>(xyz.size() / 3);
  w.write(std::uint32_t(1));
  w.write(n);
  w.sequence(3);
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    w.string(names[i]);
    w.write(4 * i);
    w.write(std::uint8_t(7));  // FLOAT32
    w.write(std::uint32_t(1));
  }
  w.boolean(false);
  w.write(std::uint32_t(12));
  w.write(12 * n);
  w.sequence(12 * n);
  w.bytes(xyz.data(), 12 * std::size_t(n));
  w.boolean(true);
  return w.data();
}

std::vector<std::uint8_t> pose_stamped_cdr(const Pose3& p, Stamp stamp, const std::string& frame) {
  CdrWriter w;
  header(w, stamp, frame);
  pose(w, p);
  return w.data();
}

std::vector<std::uint8_t> path_cdr(const std::vector<std::pair<Stamp, Pose3>>& poses, Stamp stamp,
                                   const std::string& frame) {
  CdrWriter w;
  header(w, stamp, frame);
  w.sequence(static_cast<std::uint32_t>(poses.size()));
  for (const auto& [s, p] : poses) {
    header(w, s, frame);
    pose(w, p);
  }
  return w.data();
}

std::vector<std::uint8_t> tf_cdr(const Pose3& parent_T_child, Stamp stamp, const std::string& parent,
                                 const std::string& child) {
  CdrWriter w;
  w.sequence(1);
  header(w, stamp, parent);
  w.string(child);
  pose(w, parent_T_child);  // translation then rotation: a Transform is laid out as a Pose
  return w.data();
}

std::vector<std::uint8_t> diagnostics_cdr(const std::vector<DiagnosticStatus>& status, Stamp stamp) {
  CdrWriter w;
  header(w, stamp, "");
  w.sequence(static_cast<std::uint32_t>(status.size()));
  for (const DiagnosticStatus& s : status) {
    w.write(s.level);
    w.string(s.name);
    w.string(s.message);
    w.string(s.hardware_id);
    w.sequence(static_cast<std::uint32_t>(s.values.size()));
    for (const auto& [k, v] : s.values) {
      w.string(k);
      w.string(v);
    }
  }
  return w.data();
}

}  // namespace esoc::ros2
