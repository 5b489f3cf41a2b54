// Scans from a rosbag2 recording (ros2/recording) as a ScanSource, as the
// ROS 1 bag source reads them: the sensor_msgs/msg/PointCloud2 messages of
// one topic in order, each posed from the nav_msgs/msg/Odometry messages
// that bracket its header stamp (and an IMU topic's heading, given one),
// through the LiDAR's mount from /tf_static (or /tf when the recording has
// no static transforms) or given. A scan no odometry brackets is counted and
// skipped. A malformed message is an error naming the file, its topic,
// index and stamp; a malformed file one naming the byte or row.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "io/recording_source.hpp"

namespace esoc::ros2 {

class BagSource final : public RecordingSource {
 public:
  // Opens the recording, resolves the topics and reads the odometry, IMU
  // and transforms; throws naming the recording (listing its topics when
  // one cannot be picked) or the message at fault. At most `limit` scans (0: all).
  explicit BagSource(const RecordingOptions& options, std::size_t limit = 0);
  ~BagSource() override;

  void limit_to(std::size_t limit) override;  // before the first next()
  void rewind() override;                     // back to the first cloud; the counts start over

  std::string describe() const override;
  std::optional<std::size_t> size() const override;
  bool next(Scan& scan) override;

  const RecordingCounts& counts() const override;
  const std::string& cloud_topic() const override;
  const std::string& odom_topic() const override;  // empty: none

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace esoc::ros2
