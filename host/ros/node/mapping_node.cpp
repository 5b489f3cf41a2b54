#include "ros/node/mapping_node.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <diagnostic_msgs/KeyValue.h>
#include <geometry_msgs/TransformStamped.h>

#include "core/param_table.hpp"
#include "io/poses.hpp"
#include "opencl/backend_factory.hpp"
#include "ros/ros_messages.hpp"
#include "ros/serialized_check.hpp"
#include "core/summary.hpp"

namespace esoc::ros1 {
namespace {

constexpr std::size_t kLatencyWindow = 1000;  // scans in the p50/p95 of /diagnostics

double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A ROS parameter's value as the text its CLI flag takes.
std::string text_of(XmlRpc::XmlRpcValue& v, const std::string& name) {  // its conversions are not const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeString: return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char s[32];
      std::snprintf(s, sizeof(s), "%.17g", static_cast<double>(v));
      return s;
    }
    default: throw std::invalid_argument("~" + name + ": expected a string or a number");
  }
}

std::string underscored(std::string flag) {
  std::replace(flag.begin(), flag.end(), '-', '_');
  return flag;
}

diagnostic_msgs::KeyValue kv(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue k;
  k.key = key;
  k.value = value;
  return k;
}

OpenClOptions opencl_options(const NodeOptions& o) {
  OpenClOptions cl;
  cl.device = o.device;
  return cl;
}

// Whether two parameter sets are the same, as the table writes them.
bool same_params(const Params& a, const Params& b) {
  for (const ParamField& f : param_fields())
    if (f.get(a) != f.get(b)) return false;
  return true;
}

}  // namespace

NodeOptions read_node_options(const ros::NodeHandle& nh) {
  NodeOptions o;
  auto text = [&](const char* name, std::string& into) {
    if (!nh.hasParam(name)) return;
    XmlRpc::XmlRpcValue v;
    nh.getParam(name, v);
    into = text_of(v, name);
  };
  auto count = [&](const char* name, std::size_t& into) {
    if (!nh.hasParam(name)) return;
    int v = 0;
    if (!nh.getParam(name, v) || v < 1) throw std::invalid_argument(std::string("~") + name + ": expected an integer >= 1");
    into = static_cast<std::size_t>(v);
  };
  text("backend", o.backend);
  text("device", o.device);
  text("cloud_topic", o.cloud_topic);
  text("odom_topic", o.odom_topic);
  text("imu_topic", o.imu_topic);
  text("odom_frame", o.odom_frame);
  text("base_frame", o.base_frame);
  text("registered_frame", o.registered_frame);
  std::string mount;
  text("lidar_mount", mount);
  if (!mount.empty()) {
    try {
      o.mount = parse_mount(mount);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("~lidar_mount: ") + e.what());
    }
  }
  count("publish_every", o.publish_every);
  count("queue_size", o.queue_size);
  if (nh.hasParam("odom_wait") && (!nh.getParam("odom_wait", o.odom_wait_s) || !(o.odom_wait_s >= 0)))
    throw std::invalid_argument("~odom_wait: expected seconds >= 0");
  check_backend_name(o.backend, "~backend");
  // The map parameters through the one table: the same names, checks and defaults as the command line's.
  std::vector<ParamSetting> settings;
  for (const ParamField& f : param_fields()) {
    std::string value;
    text(underscored(f.name).c_str(), value);
    if (!value.empty()) settings.push_back({f.name, value});
  }
  o.params = resolve_params(settings);
  o.settings = settings;
  if (o.odom_topic.empty() && o.params.registration.mode == Registration::Off)
    throw std::invalid_argument("~odom_topic is empty: without registration the scans need odometry");
  if (!o.imu_topic.empty() && o.odom_topic.empty())
    throw std::invalid_argument("~imu_topic gives the odometry's heading: it needs ~odom_topic");
  return o;
}

MappingNode::MappingNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const NodeOptions& options)
    : private_nh_(private_nh),
      options_(options),
      pipeline_(make_pipeline(options.backend, options.params, opencl_options(options))),
      tf_listener_(tf_buffer_),
      pairing_(options.queue_size, options.odom_wait_s, !options.odom_topic.empty(), !options.imu_topic.empty()) {
  map_pub_ = private_nh.advertise<sensor_msgs::PointCloud2>("map", 1, true);
  diagnostics_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  pose_pub_ = private_nh.advertise<nav_msgs::Odometry>("pose", 10);
  if (!options.odom_topic.empty()) odometry_ = nh.subscribe(options.odom_topic, 200, &MappingNode::on_odometry, this);
  if (!options.imu_topic.empty()) imu_ = nh.subscribe(options.imu_topic, 400, &MappingNode::on_imu, this);
  clouds_ = nh.subscribe(options.cloud_topic, 10, &MappingNode::on_cloud, this);
  publish_service_ = private_nh.advertiseService("publish_map", &MappingNode::on_publish_map, this);
  master_watch_ = std::make_unique<MasterWatch>([this] {
    publish_service_.shutdown();
    publish_service_ = private_nh_.advertiseService("publish_map", &MappingNode::on_publish_map, this);
  });
  worker_ = std::thread(&MappingNode::work, this);
  ROS_INFO("esoc_lam: %s; clouds %s, odometry %s%s%s; map on %s every %zu integrated scans", pipeline_->engine().describe().c_str(),
           options.cloud_topic.c_str(), options.odom_topic.empty() ? "none (registration alone)" : options.odom_topic.c_str(),
           options.imu_topic.empty() ? "" : ", IMU ", options.imu_topic.c_str(), map_pub_.getTopic().c_str(),
           options.publish_every);
}

MappingNode::~MappingNode() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void MappingNode::warn_if_reset(std::size_t resets_before, const std::string& name) {
  const PairingCounts& c = pairing_.counts();
  const std::size_t stale = c.stale + c.odometry_stale + c.imu_stale;
  if (stale != stale_warned_) {
    ROS_WARN("esoc_lam: %zu message(s) stamped more than a second before their topic's newest, followed by messages "
             "on time, were skipped as stale (before %s)", stale - stale_warned_, name.c_str());
    stale_warned_ = stale;
  }
  if (c.time_resets == resets_before) return;
  tf_buffer_.clear();  // as tf2_ros does when ROS time jumps back; static transforms stay
  ROS_WARN("esoc_lam: %s: the clock went back more than a second (a bag played again?); the queued scans and "
             "the odometry history are cleared, mapping goes on into the same map", name.c_str());
}

void MappingNode::on_cloud(const Serialized<sensor_msgs::PointCloud2>::ConstPtr& raw) {
  PendingScan scan;
  scan.arrived = steady_now();
  const ros::Time stamp = header_stamp(raw->bytes);
  std::unique_lock<std::mutex> lock(mutex_);
  scan.name = message_name(options_.cloud_topic, cloud_index_++, stamp);
  lock.unlock();
  try {
    const auto msg = deserialize_checked<sensor_msgs::PointCloud2>(raw->bytes, check_serialized_cloud);
    decode_cloud(msg, scan.xyz, &scan.point_times);
    scan.frame = msg.header.frame_id;
    scan.stamp = msg.header.stamp.toSec();
  } catch (const std::invalid_argument& e) {
    lock.lock();
    ++malformed_clouds_;
    ROS_WARN("esoc_lam: %s: %s; skipped", scan.name.c_str(), e.what());
    return;
  }
  lock.lock();
  const std::string name = scan.name;
  const std::size_t resets = pairing_.counts().time_resets;
  const bool added = pairing_.add_scan(std::move(scan));
  warn_if_reset(resets, name);
  if (!added) {
    ROS_WARN("esoc_lam: %s: its stamp is not after the previous cloud's; skipped", name.c_str());
    return;
  }
  lock.unlock();
  wake_.notify_one();
}

void MappingNode::on_odometry(const Serialized<nav_msgs::Odometry>::ConstPtr& raw) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time stamp = header_stamp(raw->bytes);
  const std::string name = message_name(options_.odom_topic, odometry_index_++, stamp);
  const std::size_t resets = pairing_.counts().time_resets;
  try {
    const auto msg = deserialize_checked<nav_msgs::Odometry>(raw->bytes, check_serialized_odometry);
    if (!pairing_.add_odometry(msg.header.stamp.toSec(), pose_of(msg.pose.pose)))
      ROS_WARN("esoc_lam: %s: its stamp is not after the previous odometry's; skipped", name.c_str());
    warn_if_reset(resets, name);
  } catch (const std::invalid_argument& e) {
    ++malformed_odometry_;
    ROS_WARN("esoc_lam: %s: %s; skipped", name.c_str(), e.what());
  }
  wake_.notify_one();
}

void MappingNode::on_imu(const Serialized<sensor_msgs::Imu>::ConstPtr& raw) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time stamp = header_stamp(raw->bytes);
  const std::string name = message_name(options_.imu_topic, imu_index_++, stamp);
  const std::size_t resets = pairing_.counts().time_resets;
  try {
    const auto msg = deserialize_checked<sensor_msgs::Imu>(raw->bytes, check_serialized_imu);
    if (!pairing_.add_imu(msg.header.stamp.toSec(), orientation_of(msg)))
      ROS_WARN("esoc_lam: %s: its stamp is not after the previous IMU message's; skipped", name.c_str());
    warn_if_reset(resets, name);
  } catch (const std::invalid_argument& e) {
    ++malformed_imu_;
    ROS_WARN("esoc_lam: %s: %s; skipped", name.c_str(), e.what());
  }
  wake_.notify_one();
}

bool MappingNode::on_publish_map(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map_requested_ = true;
  }
  wake_.notify_one();
  res.success = true;
  res.message = "the map is published on " + map_pub_.getTopic();
  return true;
}

void MappingNode::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  double last_diagnostics = steady_now();
  while (!stopping_) {
    const double now = steady_now();
    std::optional<PendingScan> scan = pairing_.next(now);
    if (scan) {
      lock.unlock();
      map_one(*scan);
      lock.lock();
      last_diagnostics = steady_now();
      continue;
    }
    if (now - last_diagnostics >= 1.0) {  // a heartbeat while no scan comes
      last_diagnostics = now;
      lock.unlock();
      publish_diagnostics(nullptr, 0);
      lock.lock();
      continue;
    }
    if (map_requested_) {
      map_requested_ = false;
      lock.unlock();
      publish_map(last_stamp_);
      lock.lock();
      continue;
    }
    // Woken by a message, or soon, to skip scans that waited too long.
    wake_.wait_for(lock, std::chrono::milliseconds(20));
  }
}

bool MappingNode::mount_for(const std::string& frame, const std::string& name) {
  if (mount_) return true;
  if (options_.mount || frame.empty() || frame == options_.base_frame || options_.odom_topic.empty()) {
    mount_ = options_.mount.value_or(Pose3::Identity());
    return true;
  }
  try {
    const auto t = tf_buffer_.lookupTransform(options_.base_frame, frame, ros::Time(0), ros::Duration(0.5));
    mount_ = pose_of(t.transform);
    ROS_INFO("esoc_lam: LiDAR mount %s -> %s from TF", options_.base_frame.c_str(), frame.c_str());
    return true;
  } catch (const std::exception& e) {
    ++no_mount_;
    ROS_WARN_THROTTLE(5, "esoc_lam: %s: no transform %s -> %s (%s); skipped (set ~lidar_mount)", name.c_str(),
                      options_.base_frame.c_str(), frame.c_str(), e.what());
    return false;
  }
}

void MappingNode::map_one(PendingScan& scan) {
  if (!mount_for(scan.frame, scan.name)) return;
  const std::optional<Pose3> lidar = scan.pose ? std::optional<Pose3>(*scan.pose * *mount_) : std::nullopt;
  ros::Time stamp;
  stamp.fromSec(scan.stamp);
  ScanRecord r;
  try {
    if (!resolved_) resolve_with(scan.xyz);
    r = pipeline_->process(processed_, scan.xyz, lidar, scan.stamp,
                           scan.point_times.empty() ? nullptr : &scan.point_times);
  } catch (const std::exception& e) {  // e.g. more points than the input capacity
    ++failed_;
    ROS_ERROR("esoc_lam: %s: %s; skipped", scan.name.c_str(), e.what());
    return;
  }
  ++processed_;
  last_stamp_ = stamp;
  totals_.add(r);
  if (r.registration.odometry_jump) {
    ROS_WARN("esoc_lam: %s: the odometry stepped more than %.2f m since the last scan; predicted without it",
             scan.name.c_str(), options_.params.registration.odometry_jump_m);
  }
  if (pipeline_->started()) publish_pose(r.pose, stamp);  // registered, or the odometry's
  const bool integrated = r.outcome == Outcome::Init || r.outcome == Outcome::Integrated;
  if (integrated && ++integrated_ % options_.publish_every == 0) publish_map(stamp);
  const double latency_ms = (steady_now() - scan.arrived) * 1e3;  // subscription to publication
  if (recent_latency_ms_.size() < kLatencyWindow) {
    recent_latency_ms_.push_back(latency_ms);
    recent_pipeline_ms_.push_back(r.latency_ms);
  } else {
    recent_latency_ms_[latency_at_ % kLatencyWindow] = latency_ms;
    recent_pipeline_ms_[latency_at_++ % kLatencyWindow] = r.latency_ms;
  }
  publish_diagnostics(&r, latency_ms);
}

void MappingNode::resolve_with(const std::vector<float>& first_scan) {
  resolved_ = true;
  if (options_.params.engine != Engine::Hash) return;
  PlatformGuess guess;
  const Params params = resolve_params(options_.settings, &first_scan, &guess);
  ROS_INFO("esoc_lam: platform %s (ground %s %.2f m below the sensor, tilted %.1f degrees); range %s m, floor %s m",
           platform_name(params.hash.platform), guess.ground_found ? "found" : "not found", guess.ground_height_m,
           guess.tilt_deg, find_param("range")->get(params).c_str(), find_param("floor")->get(params).c_str());
  if (same_params(params, options_.params)) return;
  pipeline_.reset();  // its device memory before the new one's
  pipeline_.emplace(make_pipeline(options_.backend, params, opencl_options(options_)));
  options_.params = params;
}

void MappingNode::publish_map(const ros::Time& stamp) {
  if (!pipeline_->started()) return;
  std_msgs::Header h;
  h.stamp = stamp;
  h.frame_id = options_.odom_frame;
  map_pub_.publish(cloud_message(pipeline_->map(Frame::World), h));
}

void MappingNode::publish_pose(const Pose3& lidar, const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = options_.odom_frame;
  o.child_frame_id = options_.registered_frame;
  o.pose.pose = pose_message(lidar);
  pose_pub_.publish(o);
  geometry_msgs::TransformStamped t;
  t.header = o.header;
  t.child_frame_id = o.child_frame_id;
  t.transform = transform_message(lidar);
  tf_broadcaster_.sendTransform(t);
}

void MappingNode::publish_diagnostics(const ScanRecord* r, double latency_ms) {
  diagnostic_msgs::DiagnosticStatus s;
  s.name = "esoc_lam: mapping";
  s.hardware_id = pipeline_->engine().describe();
  PairingCounts c;
  std::size_t malformed = 0, queued = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = pairing_.counts();
    malformed = malformed_clouds_ + malformed_odometry_ + malformed_imu_;
    queued = pairing_.queued();
  }
  const std::size_t lost =
      c.dropped_queue + c.unbracketed + c.out_of_order + c.stale + c.odometry_stale + c.imu_stale + c.dropped_reset +
      malformed + no_mount_ + failed_;
  const std::vector<std::string> starving = starving_notes(totals_.counts(), options_.params);
  s.level = lost || !starving.empty() ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  s.message = lost ? std::to_string(lost) + " scans or messages lost (see values)"
              : !starving.empty() ? starving.front()
                                  : "mapping";
  const LatencyStats l = latency_stats(recent_latency_ms_), p = latency_stats(recent_pipeline_ms_);
  auto n = [](std::size_t v) { return std::to_string(v); };
  auto ms = [](double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.3f", v);
    return std::string(b);
  };
  s.values = {kv("scans_received", n(c.received)),
              kv("scans_processed", n(processed_)),
              kv("scans_integrated", n(integrated_)),
              kv("outcome", r ? outcome_name(r->outcome) : "-"),
              kv("points_in", r ? n(r->points_in) : "-"),
              kv("map_points", r ? n(r->map_size) : "-"),
              kv("latency_ms", r ? ms(latency_ms) : "-"),
              kv("latency_p50_ms", ms(l.p50)),
              kv("latency_p95_ms", ms(l.p95)),
              kv("pipeline_p50_ms", ms(p.p50)),
              kv("pipeline_p95_ms", ms(p.p95)),
              kv("queued", n(queued)),
              kv("dropped_queue_full", n(c.dropped_queue)),
              kv("skipped_no_odometry", n(c.unbracketed)),
              kv("skipped_stamp_order", n(c.out_of_order)),
              kv("skipped_stale", n(c.stale)),
              kv("odometry_stale", n(c.odometry_stale)),
              kv("imu_stale", n(c.imu_stale)),
              kv("skipped_no_mount", n(no_mount_)),
              kv("skipped_pipeline_error", n(failed_)),
              kv("malformed_clouds", n(malformed_clouds_)),
              kv("malformed_odometry", n(malformed_odometry_)),
              kv("malformed_imu", n(malformed_imu_)),
              kv("odometry_stamp_order", n(c.odometry_out_of_order)),
              kv("time_resets", n(c.time_resets)),
              kv("dropped_time_reset", n(c.dropped_reset)),
              kv("master_reconnections", n(master_watch_ ? master_watch_->reconnections() : 0))};
  const Summary& totals = totals_.counts();
  if (r && r->registration.ran) {
    std::size_t fallbacks = 0;
    for (const auto& [reason, count] : totals.registration.fallbacks) fallbacks += count;
    s.values.push_back(kv("registration_iterations", n(r->registration.iterations)));
    s.values.push_back(kv("registration_fallback", r->registration.fallback ? r->registration.fallback : "no"));
    s.values.push_back(kv("registration_fallbacks", n(fallbacks)));
    s.values.push_back(kv("odometry_jumps", n(totals.registration.odometry_jumps)));
  }
  for (const auto& [name, count] : totals.drops) s.values.push_back(kv("drops_" + name, n(count)));
  for (const std::string& note : starving) s.values.push_back(kv("warning", note));
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  a.status.push_back(s);
  diagnostics_pub_.publish(a);
}

}  // namespace esoc::ros1
