// Pairing a scan with its pose in a pose file: by the number in the scan's
// name (KITTI lines, BALM's CSV) or by time (TUM). Both give the pose's
// place in the file, for PoseIndex::at.
#pragma once

#include <string>

#include "io/poses.hpp"

namespace esoc {

// Pose `number` of the file; throws naming `scan` when there is none.
std::size_t pose_by_index(const PoseIndex& poses, unsigned long long number, const std::string& scan);

// The pose nearest `time` within `tolerance_s` (a binary search when the
// file's times ascend); throws naming `scan`, its time and the nearest
// pose's line when there is none.
std::size_t pose_by_time(const PoseIndex& poses, double time, double tolerance_s, const std::string& scan);

}  // namespace esoc
