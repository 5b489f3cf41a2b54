#include "io/folder_source.hpp"

#include <algorithm>
#include <new>
#include <stdexcept>
#include <string>

#include "io/interrupt.hpp"

namespace esoc {

FolderSource::FolderSource(const Sequence& sequence, std::size_t limit)
    : sequence_(sequence), count_(limit ? std::min(limit, sequence.size()) : sequence.size()) {}

std::string FolderSource::describe() const {
  if (!sequence_.has_poses()) return std::to_string(sequence_.size()) + " scans, no poses";
  return std::to_string(sequence_.size()) + " scans, poses " + sequence_.pose_path() + " [" +
         pose_format_name(sequence_.pose_format()) + "]";
}

bool FolderSource::next(Scan& scan) {
  throw_if_interrupted();
  if (at_ == count_) return false;
  const ScanEntry& e = sequence_.scan(at_);
  try {
    sequence_.load(at_, scan.xyz);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error(e.path + ": out of memory reading the scan (" + std::to_string(scan.xyz.capacity() / 3) +
                             " points held)");
  }
  scan.index = at_;
  scan.time = e.time;
  scan.has_time = e.has_time;
  scan.pose = sequence_.has_poses() ? std::optional<Pose3>(e.pose) : std::nullopt;
  scan.name = e.path;
  ++at_;
  return true;
}

}  // namespace esoc
