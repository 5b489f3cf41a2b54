// Where scans come from: one interface that yields them in order, each with
// its place, time stamp, points and, when the source has one, its odometry
// pose. A folder of files (io/folder_source), scans in memory, and later a
// ROS bag or a live topic are sources; the pipeline does not know which.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/pose.hpp"

namespace esoc {

struct Scan {
  std::size_t index = 0;      // its place in the source, from 0
  double time = 0;            // seconds
  bool has_time = false;      // false: the source has no times (time is the index)
  std::vector<float> xyz;     // packed, LiDAR frame
  std::vector<float> point_times;  // each point's time from `time` (s), when the cloud has them; else empty
  std::optional<Pose3> pose;  // the odometry pose, when the source has one
  std::string name;           // for messages: a file, or a topic and message
};

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  virtual std::string describe() const = 0;
  // How many scans it will yield, when known in advance (for progress).
  virtual std::optional<std::size_t> size() const = 0;
  // The next scan into `scan`, reusing its memory; false after the last.
  // Throws naming the scan (file, or topic and message) when it is bad.
  virtual bool next(Scan& scan) = 0;
  // The inputs it skipped so far, by reason (counted, never guessed at).
  virtual std::vector<std::pair<std::string, std::size_t>> skipped() const { return {}; }
};

// Scans already in memory, with their poses (tests, benchmarks).
class MemorySource final : public ScanSource {
 public:
  MemorySource(const std::vector<std::vector<float>>& scans, const std::vector<Pose3>& poses)
      : scans_(scans), poses_(poses) {}
  std::string describe() const override { return "scans in memory"; }
  std::optional<std::size_t> size() const override { return scans_.size(); }
  bool next(Scan& scan) override {
    if (at_ == scans_.size()) return false;
    scan.index = at_;
    scan.time = static_cast<double>(at_);
    scan.has_time = false;
    scan.xyz = scans_[at_];
    scan.pose = at_ < poses_.size() ? std::optional<Pose3>(poses_[at_]) : std::nullopt;
    scan.name = "scan " + std::to_string(at_);
    ++at_;
    return true;
  }

 private:
  const std::vector<std::vector<float>>& scans_;
  const std::vector<Pose3>& poses_;
  std::size_t at_ = 0;
};

}  // namespace esoc
