#include "core/registration/aligner.hpp"

#include <algorithm>
#include <cmath>

#include "core/registration/gauss_newton.hpp"

namespace esoc {
namespace {

// With fewer correspondences than kMinCorrespondences (params.hpp) or than
// this share of the points, the prior stays.
constexpr double kMinCorrespondenceShare = 0.05;
// Converged once the solved step (before kStepGain) moves the sensor, and
// a point at the lever arm by its rotation, less than this.
constexpr double kStepDisplacement = 1e-3;  // m
// Successive Gauss-Newton steps shrink about twofold (the correspondences
// are voxels' planes, re-chosen at every pose, and the kernel re-weighs
// them): each step is taken this much longer. On an exact quadratic the
// error then flips sign at half its size, no worse than the twofold; at
// the twofold it falls fourfold.
constexpr double kStepGain = 1.5;
// The robust kernel's width: a third of the correspondence distance at the
// first iteration, then this many times the last residual's weighted RMS
// (the inliers' spread: a robust scale), within kMinKernel and that third.
// At the true pose, points whose plane is not theirs (box edges and
// corners) keep residuals that pull in proportion to the width; the
// narrower width leaves less of that bias. At three RMS an inlier one RMS
// off keeps 81 % of its weight (docs/registration.md has the test that
// chose three).
constexpr double kKernelPerResidual = 3.0;
// Not below the sensor's own noise (an RS-16's is +-2 cm): a narrower
// width weighs down the inliers themselves.
constexpr double kMinKernel = 0.01;  // m
// The kernel support is weighed at: 2.5 times the RS-16's and the HDL-64E's
// range noise (2 cm), so that a point off its plane by a few noise widths
// counts little.
constexpr double kSupportKernel = 0.05;  // m
// A result this far from the prior is taken for a false alignment, not a
// correction: odometry between two scans is not that wrong.
constexpr double kJumpDistances = 3.0;  // correspondence distances in use
constexpr double kJumpDeg = 10.0;

double term(const RegistrationSystem& s, int k) { return static_cast<double>(s[k]) / ESOC_REG_ONE; }

// The translation block's trace: the correspondences' weights summed, each
// normal being a unit vector.
double weight_of(const RegistrationSystem& s) {
  return term(s, esoc_reg_h_index(0, 0)) + term(s, esoc_reg_h_index(1, 1)) + term(s, esoc_reg_h_index(2, 2));
}

}  // namespace

double support(HashBackend& map, const Pose3& pose, double reach_m) {
  const RegistrationSystem s = map.registration_system(rigid_of(pose), static_cast<float>(reach_m * reach_m),
                                                       static_cast<float>(kSupportKernel * kSupportKernel));
  return weight_of(s);
}

RegistrationResult align_to_map(const RegistrationParams& params, HashBackend& map, const Pose3& start, PriorSource source,
                                const RegistrationPoints& points, double max_distance_m) {
  RegistrationResult res;
  res.ran = true;
  res.points = points.count;
  res.pose = start;
  const double tau = max_distance_m, widest = tau / 3.0, lever_arm_m = points.lever_arm_m;
  // With no motion known, x, y and yaw have no prior to keep: only what
  // the geometry does not see at all is held.
  const double planar_bound = source == PriorSource::Odometry ? params.degeneracy
                              : source == PriorSource::Motion ? params.degeneracy_no_odometry
                                                              : kUnseen;
  res.max_distance_m = tau;
  const auto max_dist_sq = static_cast<float>(tau * tau);
  double kernel = widest;
  const auto needed = std::max(kMinCorrespondences,
                               static_cast<std::uint32_t>(std::ceil(kMinCorrespondenceShare * points.count)));
  Pose3 pose = start;
  bool converged = false;
  // With planar drift the prior's height, roll and pitch are the odometry's
  // own, a measurement: weighed where the scan sees them weakly. Otherwise
  // they come from earlier registrations, whose errors in them would add
  // up from scan to scan if weighed in: held.
  const bool weigh = source == PriorSource::Odometry && params.odometry_drift == OdometryDrift::Planar &&
                     params.odometry_tilt_error_deg > 0;
  OutOfPlanePrior out_of_plane;  // the tilt error as the displacement it makes at the lever arm
  out_of_plane.error_m = lever_arm_m * params.odometry_tilt_error_deg * M_PI / 180.0;
  for (std::uint32_t it = 0; it < params.iterations; ++it) {
    if (weigh) out_of_plane.offset = step_between(start, pose);
    const RegistrationSystem s =
        map.registration_system(rigid_of(pose), max_dist_sq, static_cast<float>(kernel * kernel));
    res.iterations = it + 1;
    res.correspondences = static_cast<std::uint32_t>(s[ESOC_REG_N]);
    const double weight = weight_of(s);
    res.residual_m = weight > 0 ? std::sqrt(term(s, ESOC_REG_E) / weight) : 0.0;
    if (res.correspondences < needed) {
      res.fallback = "few correspondences";
      break;
    }
    const RegistrationStep step = solve_step(s, params.mode, lever_arm_m, planar_bound,
                                             params.degeneracy, weigh ? &out_of_plane : nullptr);
    res.held = step.held;
    res.weighed = step.weighed;
    if (step.degenerate) {
      res.fallback = "degenerate";
      break;
    }
    pose = apply_step(pose, kStepGain * step.delta);
    // With no motion known the points that fix the motion may be the last
    // to come in: the width stays, or a narrowing one would drop them.
    if (source != PriorSource::None)
      kernel = std::clamp(kKernelPerResidual * res.residual_m, std::min(kMinKernel, widest), widest);
    if (step.delta.head<3>().norm() < kStepDisplacement &&
        lever_arm_m * step.delta.tail<3>().norm() < kStepDisplacement) {
      converged = true;
      break;
    }
  }
  const PoseChange correction = pose_change(start, pose);
  res.correction_m = correction.m;
  res.correction_deg = correction.deg;
  if (!res.fallback && (res.correction_m > kJumpDistances * tau || res.correction_deg > kJumpDeg))
    res.fallback = "jump";
  if (res.fallback) {
    res.correction_m = res.correction_deg = 0;
    return res;
  }
  res.pose = pose;
  if (!converged) res.convergence = Convergence::IterationBound;
  return res;
}

}  // namespace esoc
