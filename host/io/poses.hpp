// Pose files: KITTI (3x4 row-major per line), TUM (t x y z qx qy qz qw) and
// the 4x4-per-pose CSV of the BALM data (row-major, timestamp in [3][3]).
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace esoc {

enum class PoseFormat { Auto, Kitti, Tum, Csv4x4 };

// "kitti", "tum", "csv" or "auto"; throws otherwise.
PoseFormat parse_pose_format(const std::string& name);
const char* pose_format_name(PoseFormat f);

struct PoseEntry {
  Pose3 pose = Pose3::Identity();  // world_T_lidar
  double time = 0;                 // seconds; TUM and CSV only
  bool has_time = false;
  std::size_t line = 0;            // where it starts in the file
};

struct PoseFile {
  std::string path;
  PoseFormat format = PoseFormat::Kitti;
  std::vector<PoseEntry> poses;
};

// A pose file read pose by pose: opening reads it through once, checking
// every pose and keeping where each starts (24 bytes a pose), so that a
// sequence of any length pairs its scans without holding their poses.
class PoseIndex {
 public:
  // Errors as read_poses; `each` sees every pose as it is checked.
  static PoseIndex open(const std::string& path, PoseFormat format = PoseFormat::Auto,
                        const std::function<void(const PoseEntry&)>& each = {});
  const std::string& path() const { return path_; }
  PoseFormat format() const { return format_; }
  std::size_t size() const { return places_.size(); }
  PoseEntry at(std::size_t i) const;  // read again from the file
  double time(std::size_t i) const { return places_[i].time; }  // TUM and CSV; 0 for KITTI
  bool times_ascending() const { return ascending_; }

 private:
  struct Place {
    std::uint64_t offset;  // of its first line
    std::uint64_t line;    // the line before it
    double time;
  };
  std::string path_;
  PoseFormat format_ = PoseFormat::Kitti;
  std::vector<Place> places_;
  bool ascending_ = true;
  mutable std::shared_ptr<std::ifstream> in_;  // opened at the first at()
};

// Auto detects from the first data line: commas mean CSV, 12 numbers KITTI,
// 8 numbers TUM. Errors name the file, the line and the field.
PoseFile read_poses(const std::string& path, PoseFormat format = PoseFormat::Auto);
// Its poses alone, in order.
std::vector<Pose3> poses_of(const PoseFile& file);

// The LiDAR's mounting in a KITTI odometry sequence's calib.txt: its `Tr:`
// line, 12 numbers, a 3x4 row-major transform taking the LiDAR's points into
// the camera's frame (the frame of KITTI's ground-truth poses). The other
// lines (the cameras' projections) are not read. Errors name the file, the
// line and the field (counted after `Tr:`), as the pose files' do.
Pose3 read_kitti_calibration(const std::string& path);

// Poses written one at a time, as KITTI or TUM lines (a run's trajectory,
// streamed while it goes on).
class PoseWriter {
 public:
  PoseWriter(std::ostream& out, PoseFormat format);
  void add(double time, const Pose3& pose);  // KITTI lines have no time

 private:
  std::ostream& out_;
  bool tum_;
};

// Writes poses as KITTI lines, atomically.
void write_kitti_poses(const std::string& path, const std::vector<Pose3>& poses);

// Writes poses as TUM lines (t x y z qx qy qz qw), one time per pose, atomically.
void write_tum_poses(const std::string& path, const std::vector<double>& times, const std::vector<Pose3>& poses);

// "x,y,z,roll,pitch,yaw" (metres, degrees) as the LiDAR's pose on the robot
// (rotation_rpy); throws std::invalid_argument saying what was expected.
Pose3 parse_mount(const std::string& text);

}  // namespace esoc
