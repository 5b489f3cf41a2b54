// A recording's scans (a ROS 1 bag's or a rosbag2's, ros/ and ros2/) as
// the commands take them: what to read, what was read and skipped, and the
// passes over it a command makes (a limit, a rewind) without opening and
// checking it again.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.hpp"
#include "core/scan_source.hpp"

namespace esoc {

// What to read from a recording (a ROS 1 bag or a rosbag2).
struct RecordingOptions {
  std::string path;
  // Empty: the recording's only cloud / odometry topic (none with an
  // odometry topic is allowed when poses are optional). No IMU when empty.
  std::string cloud_topic, odom_topic, imu_topic;
  std::optional<Pose3> mount;  // base_T_lidar; nothing: from the static transforms
  bool poses_optional = false;
};

struct RecordingCounts {
  std::size_t clouds = 0;        // cloud messages read
  std::size_t unbracketed = 0;   // skipped: no odometry (or IMU) message on both sides of the stamp
  std::size_t odometry = 0, imu = 0;
};

class RecordingSource : public ScanSource {
 public:
  // At most `limit` scans (0: all) from here; before the first next().
  virtual void limit_to(std::size_t limit) = 0;
  // Back to the first cloud; the counts of clouds and skips start over.
  virtual void rewind() = 0;
  virtual const RecordingCounts& counts() const = 0;
  virtual const std::string& cloud_topic() const = 0;
  virtual const std::string& odom_topic() const = 0;  // empty: none (registration alone)

  // The clouds no odometry (or IMU) message brackets on both sides.
  std::vector<std::pair<std::string, std::size_t>> skipped() const override;

 protected:
  // "KIND, N clouds on T, M odometry on O[, K IMU on I][; mount: HOW];
  // skipped (no odometry on both sides) S": describe() for both kinds.
  std::string description(const char* kind, const std::string& imu_topic, const std::string& mount_from) const;
};

}  // namespace esoc
