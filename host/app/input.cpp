#include "app/input.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/usage_error.hpp"
#include "io/poses.hpp"
#include "io/folder_source.hpp"
#ifdef ESOC_HAVE_ROS2
#include "ros2/bag_source.hpp"
#include "ros2/recording.hpp"
#endif
#ifdef ESOC_HAVE_ROS
#include "ros/bag_source.hpp"
#endif

namespace esoc::app {
namespace {

RecordingOptions recording_options(const InputSpec& f, bool poses_optional) {
  RecordingOptions o;
  o.path = f.input;
  o.cloud_topic = f.cloud_topic;
  o.odom_topic = f.odom_topic;
  o.imu_topic = f.imu_topic;
  if (!f.lidar_mount.empty()) {
    try {
      o.mount = parse_mount(f.lidar_mount);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--lidar-mount: ") + e.what());
    }
  }
  o.poses_optional = poses_optional;
  return o;
}

// A rosbag2 recording (a folder, an MCAP or SQLite file) or a ROS 1 bag.
std::unique_ptr<RecordingSource> open_recording(const InputSpec& f, bool poses_optional, std::size_t limit) {
  const RecordingOptions o = recording_options(f, poses_optional);
  namespace fs = std::filesystem;
  std::error_code e;
  if (fs::exists(f.input, e) && !fs::is_directory(f.input, e) && !fs::is_regular_file(f.input, e))
    throw std::runtime_error(f.input + ": cannot read: not a regular file");  // a FIFO is never opened
#ifdef ESOC_HAVE_ROS2
  if (ros2::is_rosbag2(f.input)) return std::make_unique<ros2::BagSource>(o, limit);
#endif
#ifdef ESOC_HAVE_ROS
  return std::make_unique<ros1::BagSource>(o, limit);
#else
  throw UsageError("--bag " + f.input + ": this esoc-lam was built without ROS 1 (its configure found no ROS 1 "
                   "packages; scripts/install-deps.sh installs them)"
#ifdef ESOC_HAVE_ROS2
                   "; rosbag2 recordings are read without them"
#endif
  );
#endif
}

}  // namespace

Input::Input(const InputSpec& flags, bool poses_optional, std::size_t max_points)
    : flags_(flags), poses_optional_(poses_optional) {
  if (!flags.bag) {
    SequenceOptions so = flags.sequence;
    so.poses_optional = poses_optional;
    so.max_points = max_points;
    sequence_ = std::make_unique<Sequence>(Sequence::open(flags.input, so));
    return;
  }
  opened_ = open_recording(flags, poses_optional, 0);  // checks the recording and its topics
  cloud_topic_ = opened_->cloud_topic();
  odom_topic_ = opened_->odom_topic();
}

std::unique_ptr<ScanSource> Input::scans(std::size_t limit) const {
  if (sequence_) return std::make_unique<FolderSource>(*sequence_, limit);
  if (opened_) {
    opened_->limit_to(limit);
    return std::move(opened_);
  }
  return open_recording(flags_, poses_optional_, limit);
}

bool Input::has_poses() const { return sequence_ ? sequence_->has_poses() : !odom_topic_.empty(); }

void Input::collect() const {
  if (poses_) return;
  poses_.emplace();
  if (sequence_) {
    for (std::size_t i = 0; i < sequence_->size(); ++i) {  // one read of each pose
      const ScanEntry e = sequence_->scan(i);
      poses_->push_back(e.pose);
      times_.push_back(e.time);
    }
    return;
  }
  // The recording as opened, when no pass has taken it yet, rewound after.
  RecordingSource* bag = opened_.get();
  const std::unique_ptr<ScanSource> fresh = bag ? nullptr : scans();
  ScanSource& source = bag ? *bag : *fresh;
  for (Scan scan; source.next(scan);) {
    poses_->push_back(scan.pose.value_or(Pose3::Identity()));
    times_.push_back(scan.time);
  }
  if (bag) bag->rewind();
}

const std::vector<Pose3>& Input::poses() const {
  collect();
  return *poses_;
}

const std::vector<double>& Input::times() const {
  collect();
  return times_;
}

void Input::for_each_file(const std::function<void(const std::string&)>& each) const {
  each(flags_.input);
  if (!sequence_) {  // a rosbag2 folder: its metadata and storage files
    if (std::filesystem::is_directory(flags_.input))
      for (const auto& e : std::filesystem::directory_iterator(flags_.input))
        if (e.is_regular_file()) each(e.path().string());
    return;
  }
  for (std::size_t i = 0; i < sequence_->size(); ++i) each(sequence_->path(i));
  if (sequence_->has_poses()) each(sequence_->pose_path());
  for (const char* side : {"times.txt", "world.txt", "gt_poses.txt", "poses.txt"}) {
    const std::filesystem::path p = std::filesystem::path(flags_.input) / side;
    if (std::filesystem::exists(p)) each(p.string());
  }
}

void Input::record(RunRecord& r) const {
  r.input = std::filesystem::absolute(flags_.input).string();
  r.time_tolerance_s = flags_.sequence.time_tolerance_s;
  if (sequence_) {
    r.poses = sequence_->has_poses() ? std::filesystem::absolute(sequence_->pose_path()).string() : "";
    r.pose_format = pose_format_name(sequence_->pose_format());
    return;
  }
  r.bag = true;
  r.poses = odom_topic_;  // empty: none (registration alone)
  r.pose_format = "odometry";
  r.cloud_topic = cloud_topic_;
  r.odom_topic = odom_topic_;
  r.imu_topic = flags_.imu_topic;
  r.lidar_mount = flags_.lidar_mount;
}

}  // namespace esoc::app
