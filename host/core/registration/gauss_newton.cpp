#include "core/registration/gauss_newton.hpp"

#include <vector>

#include <Eigen/Eigenvalues>

namespace esoc {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

double term(const RegistrationSystem& s, int k) { return static_cast<double>(s[k]) / ESOC_REG_ONE; }

}  // namespace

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

}  // namespace esoc
