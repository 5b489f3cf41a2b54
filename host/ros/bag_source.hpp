// Scans from a ROS 1 bag as a ScanSource: the sensor_msgs/PointCloud2
// messages of one topic, in order, each with its pose interpolated from the
// nav_msgs/Odometry messages that bracket its header stamp (and, given an
// IMU topic, its heading from sensor_msgs/Imu, as the paper's rotation
// module takes it), through the LiDAR's mounting on the robot (REP 105:
// odom -> base_link -> the cloud's frame, from /tf_static or given).
// A scan that no odometry brackets is counted and skipped, never guessed.
// A malformed message is an error naming its topic, index and stamp; a
// malformed bag one naming the byte (bag_check, before rosbag reads it).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "io/recording_source.hpp"

namespace rosbag {
class Bag;
}

namespace esoc::ros1 {

using BagOptions = RecordingOptions;
using BagCounts = RecordingCounts;

class BagSource final : public RecordingSource {
 public:
  // Opens the bag, resolves the topics and reads the odometry, IMU and
  // static transforms; throws naming the bag (listing its topics when one
  // cannot be picked) or the message at fault. At most `limit` scans (0: all).
  // `reuse`, when given, is a closed rosbag::Bag to read through (closed
  // again when this source ends) instead of a new one: rosbag's constructor
  // looks its encryption plugins up (a package crawl) and allocates a 4 MB
  // LZ4 buffer, which a caller opening bag after bag (the fuzzer) then pays
  // once.
  explicit BagSource(const BagOptions& options, std::size_t limit = 0, rosbag::Bag* reuse = nullptr);
  ~BagSource() override;

  // At most `limit` scans (0: all) from here; before the first next().
  void limit_to(std::size_t limit) override;
  // Back to the first cloud, for another pass without opening (and
  // checking) the bag again; the counts of clouds and skips start over.
  void rewind() override;

  std::string describe() const override;
  std::optional<std::size_t> size() const override;
  bool next(Scan& scan) override;

  const BagCounts& counts() const override;
  const std::string& cloud_topic() const override;
  const std::string& odom_topic() const override;  // empty: none (registration alone)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace esoc::ros1
