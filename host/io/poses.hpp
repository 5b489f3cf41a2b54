// Pose files: KITTI (3x4 row-major per line), TUM (t x y z qx qy qz qw) and
// the 4x4-per-pose CSV of the BALM data (row-major, timestamp in [3][3]).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "pose.hpp"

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

// Auto detects from the first data line: commas mean CSV, 12 numbers KITTI,
// 8 numbers TUM. Errors name the file, the line and the field.
PoseFile read_poses(const std::string& path, PoseFormat format = PoseFormat::Auto);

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

}  // namespace esoc
