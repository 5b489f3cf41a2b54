// Where the alignment starts when no motion is known (the second scan of
// scans alone, or after an odometry jump; docs/registration.md, step 9).
#pragma once

#include "core/hash_backend.hpp"
#include "core/params.hpp"
#include "core/registration/point_choice.hpp"
#include "core/registration/result.hpp"

namespace esoc {

// A car may have moved further than the search reaches, two voxel sides:
// the alignment runs first on the map in voxels eight, four, then two times
// as large (those within a tenth of the scope), each level's pose the next
// one's prior, on backends `make_level`
// builds from the map's points (the run's own kind, so every backend starts
// from the same pose). The coarse pose is taken only when it is beyond the
// search's reach of the prior; within it the larger voxels are the worse
// guide.
Pose3 coarse_start(const Params& params, HashBackend& map, const HashBackendMaker& make_level, const Pose3& prior,
                   const RegistrationPoints& points);

// The alignment from the prior ends in the basin the prior is in, which
// need not be the world's: traffic moving with a car is still in the
// LiDAR's frame, and its faces can hold the scan at "no motion". The
// alignment also runs from starts a search's reach forward, back, left and
// right of the prior; the pose that clearly more of the scan supports is
// taken (`other_start` says so).
RegistrationResult other_starts(const Params& params, HashBackend& map, const RegistrationResult& from_prior,
                                const Pose3& prior, const RegistrationPoints& points);

}  // namespace esoc
