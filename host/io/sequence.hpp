// A recorded sequence: scans on disk, each paired with a pose.
//   KITTI:  DIR/velodyne/NNNNNN.bin + DIR/poses.txt
//   PCD:    DIR/scans/*.pcd or DIR/*.pcd + a pose file (--poses, DIR/poses.txt,
//           DIR/poses.csv or the one *.csv in DIR)
// Indexed pose files (KITTI, CSV) pair the scan whose file name holds the
// number N with pose N (line N+1 of a KITTI file); TUM files pair by time,
// the scan's time taken from DIR/times.txt (one per scan, in file order) or
// from its file name (seconds, or nanoseconds for an integer of 16+ digits).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/poses.hpp"

namespace esoc {

struct SequenceOptions {
  std::string poses;                     // pose file; empty: discovered
  PoseFormat format = PoseFormat::Auto;
  double time_tolerance_s = 0.05;        // TUM pairing
  // With no pose file given or found: scans without poses (for registration
  // alone) instead of an error.
  bool poses_optional = false;
  // A scan of more points is refused from its file before it is read (the
  // raw capacity).
  std::size_t max_points = SIZE_MAX;
};

struct ScanEntry {
  std::string path;
  Pose3 pose = Pose3::Identity();
  // Seconds: from times.txt, the TUM pairing or the CSV pose; else the
  // scan's place in the sequence (has_time false).
  double time = 0;
  bool has_time = false;
};

// Opened lazily: the folder is listed once (the scans' numbers kept, 8 bytes
// a scan, when their names follow one pattern such as 000042.bin; else
// their names), the pose file is checked and indexed (PoseIndex), and a
// scan's path, pose and time are made when it is asked for.
class Sequence {
 public:
  // Discovers the scans and pairs every one with a pose; throws naming the
  // file (and the pose line) at fault.
  static Sequence open(const std::string& dir, const SequenceOptions& options = {});

  std::size_t size() const { return patterned_ ? numbers_.size() : names_.size(); }
  ScanEntry scan(std::size_t i) const;
  std::string path(std::size_t i) const;  // the scan's file, without reading its pose
  std::vector<Pose3> poses() const;  // every scan's pose, in scan order
  const std::string& pose_path() const;  // empty: no poses
  bool has_poses() const { return poses_.has_value(); }
  PoseFormat pose_format() const { return poses_ ? poses_->format() : PoseFormat::Kitti; }

  // The scan's points, packed xyz in the LiDAR frame.
  std::vector<float> load(std::size_t i) const;
  // The same into `xyz`, reusing its memory (see read_scan).
  void load(std::size_t i, std::vector<float>& xyz) const;

 private:
  std::string name(std::size_t i) const;   // the scan's file name
  std::uint64_t number(std::size_t i) const;  // the number in it
  double name_time(std::size_t i) const;    // its name as a time (TUM pairing without times.txt)
  std::size_t pose_of(std::size_t i) const;  // its place in the pose file

  std::string dir_, ext_;
  bool patterned_ = true;  // every name is prefix_ + number (zero-padded to width_) + ext_
  std::string prefix_;
  std::size_t width_ = 0;
  std::vector<std::uint64_t> numbers_;
  std::vector<std::string> names_;  // when not patterned
  std::vector<double> listed_;      // times.txt, when there is one
  std::optional<PoseIndex> poses_;
  double tolerance_s_ = 0.05;
  std::size_t max_points_ = SIZE_MAX;
};

// Packed xyz of a .bin or .pcd scan, by its extension.
std::vector<float> read_scan(const std::string& path);
// The same into `xyz`; a .bin scan reuses its memory. A scan of more than
// `max_points` points is refused before its points are read.
void read_scan(const std::string& path, std::vector<float>& xyz, std::size_t max_points = SIZE_MAX);

}  // namespace esoc
