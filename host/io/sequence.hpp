// A recorded sequence: scans on disk, each paired with a pose.
//   KITTI:  DIR/velodyne/NNNNNN.bin + DIR/poses.txt
//   PCD:    DIR/scans/*.pcd or DIR/*.pcd + a pose file (--poses, DIR/poses.txt,
//           DIR/poses.csv or the one *.csv in DIR)
// Indexed pose files (KITTI, CSV) pair the scan whose file name holds the
// number N with pose N (line N+1 of a KITTI file); TUM files pair by time,
// the scan's time taken from DIR/times.txt (one per scan, in file order) or
// from its file name (seconds, or nanoseconds for an integer of 16+ digits).
#pragma once

#include <string>
#include <vector>

#include "poses.hpp"

namespace esoc {

struct SequenceOptions {
  std::string poses;                     // pose file; empty: discovered
  PoseFormat format = PoseFormat::Auto;
  double time_tolerance_s = 0.05;        // TUM pairing
  // With no pose file given or found: scans without poses (for registration
  // alone) instead of an error.
  bool poses_optional = false;
};

struct ScanEntry {
  std::string path;
  Pose3 pose = Pose3::Identity();
  // Seconds: from times.txt, the TUM pairing or the CSV pose; else the
  // scan's place in the sequence (has_time false).
  double time = 0;
  bool has_time = false;
};

class Sequence {
 public:
  // Discovers the scans and pairs every one with a pose; throws naming the
  // file (and the pose line) at fault.
  static Sequence open(const std::string& dir, const SequenceOptions& options = {});

  std::size_t size() const { return scans_.size(); }
  const ScanEntry& scan(std::size_t i) const { return scans_[i]; }
  std::vector<Pose3> poses() const;  // every scan's pose, in scan order
  const std::string& pose_path() const { return pose_path_; }  // empty: no poses
  bool has_poses() const { return !pose_path_.empty(); }
  PoseFormat pose_format() const { return format_; }

  // The scan's points, packed xyz in the LiDAR frame.
  std::vector<float> load(std::size_t i) const;
  // The same into `xyz`, reusing its memory (see read_scan).
  void load(std::size_t i, std::vector<float>& xyz) const;

 private:
  std::vector<ScanEntry> scans_;
  std::string pose_path_;
  PoseFormat format_ = PoseFormat::Kitti;
};

// Packed xyz of a .bin or .pcd scan, by its extension.
std::vector<float> read_scan(const std::string& path);
// The same into `xyz`; a .bin scan reuses its memory.
void read_scan(const std::string& path, std::vector<float>& xyz);

}  // namespace esoc
