// One Gauss-Newton step of point-to-plane registration (docs/registration.md,
// steps 5-7): the update the summed normal equations ask for, with weakly
// seen directions held at the prior or weighed against it, and the pose
// maths around it.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "core/hash_backend.hpp"
#include "core/params.hpp"
#include "core/pose.hpp"

namespace esoc {

// An eigenvalue per unit weight this small is no information at all: such
// a direction is held even where a prior could be weighed against it.
constexpr double kUnseen = 1e-5;

// One Gauss-Newton step: the update (translation, then rotation about the
// sensor's position, world frame) that the summed system asks for, in the
// mode's degrees of freedom. Directions the geometry leaves unconstrained
// (an eigenvalue of the system, scaled per unit of weight with rotations as
// displacements at `lever_arm_m`, below the bound: `degeneracy_planar` for
// a direction mostly of x, y and yaw, such as a corridor's length,
// `degeneracy_out_of_plane` for one mostly of height, roll and pitch, such
// as the height over a cut floor) are `held` at the prior, not solved;
// `degenerate` when every direction is, or is weighed.
struct RegistrationStep {
  bool degenerate = false;
  std::uint32_t held = 0;
  std::uint32_t weighed = 0;
  Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
};
// What the prior's height, roll and pitch are worth, when the odometry
// measured them: a weakly seen direction of those is then `weighed`, the
// scan's information against the prior's (a maximum a posteriori step),
// instead of held. `offset`: the current pose from the prior, in the step's
// coordinates; `error_m`: the prior's standard error there, as a point's
// displacement at the lever arm.
struct OutOfPlanePrior {
  Eigen::Matrix<double, 6, 1> offset = Eigen::Matrix<double, 6, 1>::Zero();
  double error_m = 0;
};
RegistrationStep solve_step(const RegistrationSystem& system, Registration mode, double lever_arm_m,
                            double degeneracy_planar, double degeneracy_out_of_plane,
                            const OutOfPlanePrior* out_of_plane = nullptr);

// The pose moved by a step: R' = exp(w) R, t' = t + v.
Pose3 apply_step(const Pose3& pose, const Eigen::Matrix<double, 6, 1>& delta);
// The step that moves `from` to `to` (apply_step's inverse): v = t' - t,
// w the rotation vector of R' R^T.
Eigen::Matrix<double, 6, 1> step_between(const Pose3& from, const Pose3& to);

// How far `to` is from `from`: the translation, and the rotation (degrees).
struct PoseChange {
  double m = 0, deg = 0;
  // The largest displacement of a point at `lever_arm_m` (KISS-ICP's model
  // deviation, when `from` is a prior and `to` its registered pose).
  double displacement(double lever_arm_m) const { return m + lever_arm_m * deg * M_PI / 180.0; }
};
PoseChange pose_change(const Pose3& from, const Pose3& to);

}  // namespace esoc
