#include "registration.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace esoc {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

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
// off keeps 81 % of its weight; at two (64 %) the known-offset test's
// rotation error doubled (0.0097 degrees against 0.0047).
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
// An eigenvalue per unit weight this small is no information at all.
constexpr double kUnseen = 1e-5;

double term(const RegistrationSystem& s, int k) { return static_cast<double>(s[k]) / ESOC_REG_ONE; }

// The translation block's trace: the correspondences' weights summed, each
// normal being a unit vector.
double weight_of(const RegistrationSystem& s) {
  return term(s, esoc_reg_h_index(0, 0)) + term(s, esoc_reg_h_index(1, 1)) + term(s, esoc_reg_h_index(2, 2));
}

}  // namespace

std::vector<float> registration_points(const Params& params, const std::vector<float>& xyz) {
  const float range_sq = params.max_range_sq(), scale = params.scale_f();
  const std::int32_t floor = params.floor_fixed();
  std::vector<std::uint32_t> usable;  // decided once: the stride needs their count first
  usable.reserve(xyz.size() / 3);     // one allocation a scan, not one per doubling
  for (std::uint32_t i = 0; i < xyz.size() / 3; ++i) {
    const esoc_p3f p{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    if (esoc_hash_local_status(p, range_sq, scale, floor) == ESOC_POINT_VOXEL) usable.push_back(i);
  }
  const std::size_t stride = (usable.size() + params.registration_points - 1) / params.registration_points;
  std::vector<float> out;
  out.reserve(3 * std::min<std::size_t>(usable.size(), params.registration_points));
  for (std::size_t k = 0; k < usable.size(); k += stride)
    out.insert(out.end(), &xyz[3 * usable[k]], &xyz[3 * usable[k] + 3]);
  return out;
}

RegistrationStep solve_step(const RegistrationSystem& system, Registration mode, double lever_arm_m,
                            double degeneracy_planar, double degeneracy_out_of_plane,
                            const OutOfPlanePrior* out_of_plane) {
  Eigen::Matrix<double, 6, 6> h;
  Vec6 g;
  for (int a = 0; a < 6; ++a) {
    for (int b = a; b < 6; ++b) h(a, b) = h(b, a) = term(system, esoc_reg_h_index(a, b));
    g(a) = term(system, ESOC_REG_G + a);
  }
  const std::vector<int> dofs = mode == Registration::Planar ? std::vector<int>{0, 1, 5} : std::vector<int>{0, 1, 2, 3, 4, 5};
  const int m = static_cast<int>(dofs.size());
  Eigen::MatrixXd hs(m, m);
  Eigen::VectorXd gs(m);
  double weight = 0;  // the translation part's trace: the weight of the normals it sees
  for (int i = 0; i < m; ++i) {
    gs(i) = g(dofs[i]);
    if (dofs[i] < 3) weight += h(dofs[i], dofs[i]);
    for (int j = 0; j < m; ++j) hs(i, j) = h(dofs[i], dofs[j]);
  }
  RegistrationStep step;
  if (!(weight > 0) || !(lever_arm_m > 0)) {
    step.degenerate = true;
    step.held = static_cast<std::uint32_t>(m);
    return step;
  }
  // In units where a rotation is the displacement it makes at the lever
  // arm, per unit of weight: A u = -b with delta = S u. Directions of A whose
  // eigenvalue is below the bound are held at the prior (no update along
  // them); the others are solved. A direction mostly in x, y and yaw takes
  // the planar bound, one mostly in height, roll and pitch the other.
  Eigen::VectorXd s(m);
  for (int i = 0; i < m; ++i) s(i) = dofs[i] < 3 ? 1.0 : 1.0 / lever_arm_m;
  const Eigen::MatrixXd a = s.asDiagonal() * hs * s.asDiagonal() / weight;
  const Eigen::VectorXd b = s.asDiagonal() * gs / weight;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  // A weighed direction's information, the scan's and the prior's: the
  // curvature over the residuals' variance (their weighted mean square)
  // and one over the prior's variance; the prior pulls back to where it is.
  const double noise = term(system, ESOC_REG_E) / weight;
  const bool weigh = out_of_plane && out_of_plane->error_m > 0 && noise > 0;
  Eigen::VectorXd from_prior = Eigen::VectorXd::Zero(m);
  if (weigh)
    for (int i = 0; i < m; ++i) from_prior(i) = out_of_plane->offset(dofs[i]) / s(i);
  const double prior_info = weigh ? 1.0 / (out_of_plane->error_m * out_of_plane->error_m) : 0.0;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const double lambda = eig.eigenvalues()(i);
    const Eigen::VectorXd v = eig.eigenvectors().col(i);
    double planar_share = 0;
    for (int j = 0; j < m; ++j)
      if (dofs[j] < 2 || dofs[j] == 5) planar_share += v(j) * v(j);
    const bool planar = planar_share >= 0.5;
    if (lambda < (planar ? degeneracy_planar : degeneracy_out_of_plane)) {
      if (planar || !weigh || lambda < kUnseen) {
        ++step.held;
        continue;
      }
      const double scan_info = weight * lambda / noise;
      u -= v * ((weight * v.dot(b) / noise + prior_info * v.dot(from_prior)) / (scan_info + prior_info));
      ++step.weighed;
      continue;
    }
    u -= v * (v.dot(b) / lambda);
  }
  step.degenerate = step.held + step.weighed == static_cast<std::uint32_t>(m);
  const Eigen::VectorXd d = s.asDiagonal() * u;
  for (int i = 0; i < m; ++i) step.delta(dofs[i]) = d(i);
  return step;
}

Pose3 apply_step(const Pose3& pose, const Vec6& delta) {
  const Eigen::Vector3d w = delta.tail<3>();
  const double angle = w.norm();
  const Eigen::Matrix3d rot =
      angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  Pose3 out = Pose3::Identity();
  out.linear() = rot * pose.linear();
  out.translation() = pose.translation() + delta.head<3>();
  return out;
}

Vec6 step_between(const Pose3& from, const Pose3& to) {
  const Eigen::AngleAxisd turned(to.linear() * from.linear().transpose());
  Vec6 step;
  step.head<3>() = to.translation() - from.translation();
  step.tail<3>() = turned.angle() * turned.axis();
  return step;
}

PoseChange pose_change(const Pose3& from, const Pose3& to) {
  const Pose3 change = from.inverse() * to;
  return {change.translation().norm(), Eigen::AngleAxisd(change.linear()).angle() * 180.0 / M_PI};
}

Registrar::Registrar(const Params& params) : params_(params) {}

double Registrar::max_distance(PriorSource source) const {
  // From --registration-distance up to the two cells the search reaches, as
  // the priors' errors grow (three of their standard deviations, KISS-ICP's
  // rule). Not below the flag, nor below a voxel side, the planes' scale:
  // on the simulated street at 30 m (0.3 m voxels, no poses) 0.15 m lost
  // track (2.8 m ATE against 0.004 m).
  // With no motion known (scans alone, the second scan), the whole reach: a
  // car may have moved a metre.
  const double least = std::max(params_.registration_distance_m, params_.hash_leaf_m);
  const double most = 2.0 * params_.hash_leaf_m;
  if (source == PriorSource::None) return most;
  if (deviations_ == 0) return least;
  const double sigma = std::sqrt(deviation_sq_sum_ / deviations_);
  return std::clamp(3.0 * sigma, least, most);
}

double Registrar::support(HashBackend& backend, const Pose3& pose) const {
  const double tau = max_distance(PriorSource::None);
  const RegistrationSystem s = backend.registration_system(rigid_of(pose), static_cast<float>(tau * tau),
                                                           static_cast<float>(kSupportKernel * kSupportKernel));
  return weight_of(s);
}

RegistrationResult Registrar::align(HashBackend& backend, const Pose3& prior, PriorSource source,
                                    std::uint32_t points, double lever_arm_m) {
  RegistrationResult res;
  res.ran = true;
  res.points = points;
  res.pose = prior;
  const double tau = max_distance(source), widest = tau / 3.0;
  // With no motion known, x, y and yaw have no prior to keep: only what
  // the geometry does not see at all is held.
  const double planar_bound = source == PriorSource::Odometry ? params_.registration_degeneracy
                              : source == PriorSource::Motion ? params_.registration_degeneracy_no_odometry
                                                              : kUnseen;
  res.max_distance_m = tau;
  const auto max_dist_sq = static_cast<float>(tau * tau);
  double kernel = widest;
  const auto needed =
      std::max(kMinCorrespondences, static_cast<std::uint32_t>(std::ceil(kMinCorrespondenceShare * points)));
  Pose3 pose = prior;
  // With planar drift the prior's height, roll and pitch are the odometry's
  // own, a measurement: weighed where the scan sees them weakly. Otherwise
  // they come from earlier registrations, whose errors in them would add
  // up from scan to scan if weighed in: held.
  const bool weigh = source == PriorSource::Odometry && params_.odometry_drift == OdometryDrift::Planar &&
                     params_.odometry_tilt_error_deg > 0;
  OutOfPlanePrior out_of_plane;  // the tilt error as the displacement it makes at the lever arm
  out_of_plane.error_m = lever_arm_m * params_.odometry_tilt_error_deg * M_PI / 180.0;
  for (std::uint32_t it = 0; it < params_.registration_iterations; ++it) {
    if (weigh) out_of_plane.offset = step_between(prior, pose);
    const RegistrationSystem s =
        backend.registration_system(rigid_of(pose), max_dist_sq, static_cast<float>(kernel * kernel));
    res.iterations = it + 1;
    res.correspondences = static_cast<std::uint32_t>(s[ESOC_REG_N]);
    const double weight = weight_of(s);
    res.residual_m = weight > 0 ? std::sqrt(term(s, ESOC_REG_E) / weight) : 0.0;
    if (res.correspondences < needed) {
      res.fallback = "few correspondences";
      break;
    }
    const RegistrationStep step = solve_step(s, params_.registration, lever_arm_m, planar_bound,
                                             params_.registration_degeneracy, weigh ? &out_of_plane : nullptr);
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
        lever_arm_m * step.delta.tail<3>().norm() < kStepDisplacement)
      break;
  }
  const PoseChange correction = pose_change(prior, pose);
  res.correction_m = correction.m;
  res.correction_deg = correction.deg;
  if (!res.fallback && (res.correction_m > kJumpDistances * tau || res.correction_deg > kJumpDeg))
    res.fallback = "jump";
  if (res.fallback) {
    res.correction_m = res.correction_deg = 0;
    return res;
  }
  res.pose = pose;
  if (source == PriorSource::None) return res;  // no motion model erred
  // The motion error this scan's prior had.
  const double deviation = correction.displacement(lever_arm_m);
  deviation_sq_sum_ += deviation * deviation;
  ++deviations_;
  return res;
}

}  // namespace esoc
