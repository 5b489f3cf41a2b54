#include "ros2/run_mcap.hpp"

#include <cmath>
#include <cstdio>

#include "core/gate.hpp"
#include "core/sweep_deskew.hpp"
#include "ros2/mcap_writer.hpp"
#include "ros2/run_messages.hpp"

namespace esoc::ros2 {
namespace {

const char* const kOdom = "odom";
const char* const kLidar = "esoc_lidar";

std::uint64_t nanoseconds(double s) { return static_cast<std::uint64_t>(std::llround(s * 1e9)); }

std::string decimal(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

}  // namespace

McapRun::McapRun(std::ostream& out, std::string hardware)
    : writer_(std::make_unique<McapWriter>(out, "ros2")), hardware_(std::move(hardware)) {
  const auto channel = [&](const char* topic, const char* type) {
    return writer_->add_channel(topic, "cdr", writer_->add_schema(type, "ros2msg", schema_text(type)));
  };
  map_ = channel("/esoc_lam/map", "sensor_msgs/msg/PointCloud2");
  pose_ = channel("/esoc_lam/pose", "geometry_msgs/msg/PoseStamped");
  path_ = channel("/esoc_lam/path", "nav_msgs/msg/Path");
  tf_ = channel("/tf", "tf2_msgs/msg/TFMessage");
  diagnostics_ = channel("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray");
}

McapRun::~McapRun() = default;

void McapRun::add_scan(double time_s, const ScanRecord& r) {
  const Stamp stamp = stamp_of(time_s);
  const std::uint64_t ns = nanoseconds(time_s);
  writer_->add_message(pose_, ns, pose_stamped_cdr(r.pose, stamp, kOdom));
  writer_->add_message(tf_, ns, tf_cdr(r.pose, stamp, kOdom, kLidar));
  poses_.emplace_back(time_s, r.pose);
  DiagnosticStatus s;
  s.name = "esoc_lam: mapping";
  s.hardware_id = hardware_;
  const bool fell_back = r.registration.ran && r.registration.fallback;
  s.level = fell_back || r.implausible_step || r.outcome == Outcome::Unconverged ? 1 : 0;
  s.message = outcome_name(r.outcome);
  s.values = {{"scan", std::to_string(r.index)},
              {"outcome", outcome_name(r.outcome)},
              {"points_in", std::to_string(r.points_in)},
              {"map_points", std::to_string(r.map_size)},
              {"latency_ms", decimal(r.latency_ms)},
              {"deskewed", deskewed_name(r.deskewed)},
              {"implausible_step", r.implausible_step ? "yes" : "no"}};
  if (r.registration.ran) {
    s.values.emplace_back("registration_iterations", std::to_string(r.registration.iterations));
    s.values.emplace_back("registration_residual_m", decimal(r.registration.residual_m));
    s.values.emplace_back("registration_fallback", r.registration.fallback ? r.registration.fallback : "no");
  }
  writer_->add_message(diagnostics_, ns, diagnostics_cdr({s}, stamp));
}

void McapRun::add_map(double time_s, const std::vector<float>& world_xyz) {
  writer_->add_message(map_, nanoseconds(time_s), cloud_cdr(world_xyz, stamp_of(time_s), kOdom));
}

void McapRun::finish() {
  const double t = poses_.empty() ? 0 : poses_.back().first;
  std::vector<std::pair<Stamp, Pose3>> path;
  path.reserve(poses_.size());
  for (const auto& [time, pose] : poses_) path.emplace_back(stamp_of(time), pose);
  writer_->add_message(path_, nanoseconds(t), path_cdr(path, stamp_of(t), kOdom));
  writer_->finish();
}

}  // namespace esoc::ros2
