// An input opened for reading, whichever it is: a folder's sequence
// (io/sequence) or a ROS bag (ros/bag_source, when built with ROS). The
// commands read scans through it, and record it in the map's run record.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/run_record.hpp"
#include "core/scan_source.hpp"
#include "io/recording_source.hpp"
#include "io/sequence.hpp"

namespace esoc::app {

// What to read: a folder (its pose pairing) or a bag (its topics, the mount).
struct InputSpec {
  std::string input;  // a folder or (bag true) a bag; empty when neither given nor recorded
  SequenceOptions sequence;
  bool bag = false;
  std::string cloud_topic, odom_topic, imu_topic;
  std::string lidar_mount;  // "x,y,z,roll,pitch,yaw" (m, degrees); empty: from the bag's /tf_static
};


class Input {
 public:
  // Opens (and checks) the input; `poses_optional`: an input without poses
  // is accepted (registration alone, or ground truth given). A folder's
  // scan of more than `max_points` points (the raw capacity) is refused
  // before it is read.
  Input(const InputSpec& flags, bool poses_optional, std::size_t max_points = SIZE_MAX);

  // A new pass over the scans from the first; at most `limit` (0: all).
  std::unique_ptr<ScanSource> scans(std::size_t limit = 0) const;

  bool has_poses() const;
  // Every scan's odometry pose and time, in order (a bag: one pass over it).
  const std::vector<Pose3>& poses() const;
  const std::vector<double>& times() const;
  std::size_t size() const { return poses().size(); }
  const Sequence* sequence() const { return sequence_.get(); }  // folder inputs

  // Calls `each` with every file the input reads (scans, pose and side
  // files, or the bag).
  void for_each_file(const std::function<void(const std::string&)>& each) const;

  // The input's fields of the run record (input, poses, topics).
  void record(RunRecord& r) const;

 private:
  void collect() const;

  InputSpec flags_;
  bool poses_optional_;
  std::unique_ptr<Sequence> sequence_;
  std::string cloud_topic_, odom_topic_;  // a bag's, as resolved
  // The bag as opening it checked it and read its odometry: the first pass
  // over the scans, so that a bag is checked and its tracks read once.
  mutable std::unique_ptr<RecordingSource> opened_;
  mutable std::optional<std::vector<Pose3>> poses_;
  mutable std::vector<double> times_;
};


}  // namespace esoc::app
