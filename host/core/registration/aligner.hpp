// The Gauss-Newton loop (docs/registration.md, steps 4-8): the points last
// given to the map's backend aligned to its planes from a start pose, with a
// Geman-McClure kernel, a bounded number of iterations, and a fall-back to
// the start (said, never a jump) when the correspondences are too few, the
// geometry does not fix the pose or the result is too far to be motion.
// And the support a pose has: how much of those points lies on the planes.
#pragma once

#include "core/hash_backend.hpp"
#include "core/params.hpp"
#include "core/registration/motion_prior.hpp"
#include "core/registration/point_choice.hpp"
#include "core/registration/result.hpp"

namespace esoc {

// `max_distance_m`: how far apart correspondences may be (SearchDistance).
RegistrationResult align_to_map(const RegistrationParams& params, HashBackend& map, const Pose3& start, PriorSource source,
                                const RegistrationPoints& points, double max_distance_m);

// The robust weights of the points last given to the backend summed at
// `pose`, within `reach_m` and at a kernel of a few times a LiDAR's range
// noise. Equal on every backend (the system's fixed-point sums).
double support(HashBackend& map, const Pose3& pose, double reach_m);

}  // namespace esoc
