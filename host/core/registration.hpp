// Scan-to-map registration (docs/registration.md): Gauss-Newton on the
// point-to-plane residuals of the backend's fixed-point normal equations,
// from a prior pose, with a Geman-McClure kernel, a correspondence distance
// that adapts to the motion error seen so far, a bounded number of
// iterations, and a fall-back to the prior (said, never a jump) when the map
// is empty, the correspondences are too few or the geometry does not fix
// the pose.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "hash_backend.hpp"
#include "motion_prior.hpp"
#include "params.hpp"
#include "pose.hpp"

namespace esoc {

// The fall-back of a scan with no map to align to (the first): its pose is
// the map's origin, not a guess to warn of.
constexpr const char* kEmptyMapFallback = "empty map";

struct RegistrationResult {
  bool ran = false;              // registration was on for this scan
  Pose3 pose = Pose3::Identity();  // registered, or the prior when it fell back
  const char* fallback = nullptr;  // why the prior was kept; nullptr when aligned
  bool odometry_jump = false;      // the prior ignored the odometry's step (longer than --odometry-jump)
  bool other_start = false;        // with no motion known, aligned from a start a search's reach off the prior
  std::uint32_t points = 0;       // scan points aligned (registration_points)
  std::uint32_t iterations = 0;
  std::uint32_t correspondences = 0;  // at the last iteration
  std::uint32_t held = 0;             // directions the geometry left to the prior, last iteration
  std::uint32_t weighed = 0;          // directions weighed against the prior's error, last iteration
  double residual_m = 0;              // weighted RMS point-to-plane residual, last iteration
  double max_distance_m = 0;          // the correspondence distance used
  double correction_m = 0, correction_deg = 0;  // of the result against the prior
};

// The points registration aligns (packed xyz, LiDAR frame): the scan's
// points in scope and above the floor, every k-th so that at most
// params.registration_points remain.
std::vector<float> registration_points(const Params& params, const std::vector<float>& xyz);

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

class Registrar {
 public:
  explicit Registrar(const Params& params);

  // Aligns the `points` last given to the backend (set_registration_points),
  // whose RMS range is `lever_arm_m`, to its map, from `prior`.
  RegistrationResult align(HashBackend& backend, const Pose3& prior, PriorSource source, std::uint32_t points,
                           double lever_arm_m);
  // The distance correspondences may be apart now, from a prior of `source`.
  double max_distance(PriorSource source) const;
  // How much of the points last given to the backend lies on the map's
  // planes at `pose`: their robust weights summed, within the distance of
  // no known motion and at a kernel of a few times a LiDAR's range noise.
  // Equal on every backend (the system's fixed-point sums).
  double support(HashBackend& backend, const Pose3& pose) const;

 private:
  Params params_;
  double deviation_sq_sum_ = 0;  // squared motion errors seen (the prior against the result)
  std::uint32_t deviations_ = 0;
};

}  // namespace esoc
