// Pairing a scan with its pose in a pose file: by the number in the scan's
// name (KITTI lines, BALM's CSV) or by time (TUM). Any scan source uses these.
#pragma once

#include <string>

#include "poses.hpp"

namespace esoc {

// Pose `number` of the file; throws naming `scan` when there is none.
const PoseEntry& pose_by_index(const PoseFile& poses, unsigned long long number, const std::string& scan);

// The pose nearest `time` within `tolerance_s`; throws naming `scan`, its
// time and the nearest pose's line when there is none.
const PoseEntry& pose_by_time(const PoseFile& poses, double time, double tolerance_s, const std::string& scan);

}  // namespace esoc
