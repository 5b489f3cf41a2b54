// How a map was made, kept in the map's PCD header as comment lines
// "esoc-lam KEY VALUE" (PCL and other readers skip them), so that `evaluate`
// and `render` score and draw the map as it was made: its parameters, its
// input and pose pairing, and what the gate did with every scan.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/gate.hpp"
#include "core/params.hpp"

namespace esoc {

// The gate's outcome for every scan of a run, in order, kept as its text:
// a letter per run of equal outcomes (i init, m integrated, r revisit,
// s skipped) with its count when more than one ("ims3m" = 6 scans), so that
// a day's run stays a short line in memory and in the map's header.
class OutcomeLog {
 public:
  OutcomeLog() = default;
  OutcomeLog(std::initializer_list<Outcome> outcomes);
  void add(Outcome o, std::size_t n = 1);
  std::size_t size() const { return size_; }
  std::string text() const;
  std::vector<Outcome> expand() const;
  // The log of `text()`; throws std::invalid_argument naming a bad letter or count.
  static OutcomeLog parse(const std::string& text);
  bool operator==(const OutcomeLog& other) const { return text() == other.text(); }

 private:
  void flush();
  std::string done_;  // the runs before the last
  Outcome last_ = Outcome::Init;
  std::size_t count_ = 0, size_ = 0;
};

struct RunRecord {
  std::string input;                  // the sequence: a folder, or a bag (see below)
  std::string poses, pose_format;     // the pose file it was paired with
  double time_tolerance_s = 0.05;
  std::string frame = "world";        // the map's frame
  // "flag" -> "value" of every parameter the engine uses (the parameter table's text).
  std::vector<std::pair<std::string, std::string>> params;
  OutcomeLog outcomes;                // every processed scan, in order
  std::string trajectory, trajectory_format;  // empty when none was written
  bool bag = false;                   // input is a ROS bag, read through these:
  std::string cloud_topic, odom_topic, imu_topic, lidar_mount;
};

// The parameters of `p` that its engine uses, as flag/value text.
std::vector<std::pair<std::string, std::string>> record_params(const Params& p);

// The header comment lines of `record`; throws std::invalid_argument when a
// path holds a line break.
std::vector<std::string> record_comments(const RunRecord& record);

// The record in a map's header comments, or nothing when the map has none
// (made by another program). Throws naming `path` and the key at fault.
std::optional<RunRecord> parse_record(const std::vector<std::string>& comments, const std::string& path);

// The indices of the mapped scans (init and integrated).
std::vector<std::size_t> mapped_indices(const OutcomeLog& outcomes);

}  // namespace esoc
