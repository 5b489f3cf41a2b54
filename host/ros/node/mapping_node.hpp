// esoc_lam_node: the mapping pipeline on live topics (the paper's Figure 14):
// sensor_msgs/PointCloud2 scans, nav_msgs/Odometry and optionally
// sensor_msgs/Imu in; the map out as a latched PointCloud2 in the odom frame
// every `publish_every` integrated scans and on request (~publish_map), the
// per-scan summary on /diagnostics, and the pose each scan was mapped at
// (registered, with registration) as nav_msgs/Odometry (~pose) and TF
// (odom -> ~registered_frame). Callbacks only decode and queue
// (core/live_pairing: bounded, drops counted); one worker thread maps.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "core/live_pairing.hpp"
#include "ros/node/master_watch.hpp"
#include "core/param_table.hpp"
#include "core/pipeline.hpp"
#include "core/summary.hpp"
#include "ros/serialized_message.hpp"

namespace esoc::ros1 {

struct NodeOptions {
  std::string backend = "opencl", device;
  std::string cloud_topic = "/rslidar_points", odom_topic = "/odom", imu_topic;
  std::string odom_frame = "odom", base_frame = "base_link", registered_frame = "esoc_lidar";
  std::optional<Pose3> mount;  // base_T_lidar; nothing: from TF
  std::size_t publish_every = 10, queue_size = 4;
  double odom_wait_s = 0.5;
  Params params;  // resolved without a scan; the hash engine's again at the first one
  std::vector<ParamSetting> settings;  // as given, by the table's names
};

// The node's options from its private parameters (~backend, ~cloud_topic,
// ..., and every esoc-lam map parameter under its flag name with '_' for
// '-'); throws naming the parameter at fault.
NodeOptions read_node_options(const ros::NodeHandle& private_nh);

class MappingNode {
 public:
  MappingNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, const NodeOptions& options);
  ~MappingNode();  // stops the worker

 private:
  // Each message as its bytes, checked before they are deserialized.
  void on_cloud(const Serialized<sensor_msgs::PointCloud2>::ConstPtr& raw);
  void on_odometry(const Serialized<nav_msgs::Odometry>::ConstPtr& raw);
  void on_imu(const Serialized<sensor_msgs::Imu>::ConstPtr& raw);
  bool on_publish_map(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void work();
  void map_one(PendingScan& scan);
  // The pipeline for the parameters resolved with the first scan.
  void resolve_with(const std::vector<float>& first_scan);
  bool mount_for(const std::string& frame, const std::string& name);
  void publish_map(const ros::Time& stamp);
  void publish_pose(const Pose3& lidar, const ros::Time& stamp);
  void publish_diagnostics(const ScanRecord* r, double latency_ms);
  // After adding a message: when it reset the pairing (the clock went back),
  // the TF history is cleared too and a warning names the message; when it
  // showed held messages stale, a warning counts them.
  void warn_if_reset(std::size_t resets_before, const std::string& name);

  ros::NodeHandle private_nh_;
  NodeOptions options_;
  // Built at start-up (a device that fails, fails then) and, with the hash
  // engine, built again at the first scan when the defaults that follow the
  // platform differ from the start-up ones (resolve_params).
  std::optional<Pipeline> pipeline_;
  bool resolved_ = false;
  ros::Subscriber clouds_, odometry_, imu_;
  ros::Publisher map_pub_, pose_pub_, diagnostics_pub_;
  ros::ServiceServer publish_service_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;

  std::mutex mutex_;  // guards the pairing, the counts below and the flags
  std::condition_variable wake_;
  LivePairing pairing_;
  std::size_t cloud_index_ = 0, odometry_index_ = 0, imu_index_ = 0;
  std::size_t malformed_clouds_ = 0, malformed_odometry_ = 0, malformed_imu_ = 0;
  bool map_requested_ = false, stopping_ = false;

  // The worker's own (no lock).
  std::optional<Pose3> mount_;
  std::size_t processed_ = 0, integrated_ = 0, no_mount_ = 0, failed_ = 0;
  std::size_t stale_warned_ = 0;  // stale messages warned about (under mutex_)
  SummaryBuilder totals_;  // drops and registration over the processed scans
  // The last kLatencyWindow scans, rings: subscription to publication, and
  // the pipeline's share of it (the rest is waiting for the odometry after
  // the scan's stamp, and the queue).
  std::vector<double> recent_latency_ms_, recent_pipeline_ms_;
  std::size_t latency_at_ = 0;
  ros::Time last_stamp_;
  std::thread worker_;
  // Last: stopped first, before what it re-advertises.
  std::unique_ptr<MasterWatch> master_watch_;
};

}  // namespace esoc::ros1
