#include "eval/trajectory_error.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace esoc::eval {
namespace {

double rmse(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth, const Pose3& align) {
  double sum = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    sum += ((align * estimate[i]).translation() - truth[i].translation()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(truth.size()));
}

RelativeError relative_error(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth,
                             const std::vector<double>& along, double length) {
  RelativeError e;
  e.length_m = length;
  std::size_t j = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    j = std::max(j, i);
    while (j < truth.size() && along[j] - along[i] < length) ++j;
    if (j == truth.size()) break;
    const Pose3 error = (truth[i].inverse() * truth[j]).inverse() * (estimate[i].inverse() * estimate[j]);
    e.translation_pct += 100.0 * error.translation().norm() / length;
    e.rotation_deg_per_m += Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI / length;
    ++e.pairs;
  }
  if (e.pairs > 0) {
    e.translation_pct /= static_cast<double>(e.pairs);
    e.rotation_deg_per_m /= static_cast<double>(e.pairs);
  }
  return e;
}

}  // namespace

TrajectoryError trajectory_error(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth,
                                 const std::vector<double>& lengths_m) {
  if (estimate.size() != truth.size())
    throw std::invalid_argument("trajectory error: " + std::to_string(estimate.size()) + " estimated poses for " +
                                std::to_string(truth.size()) + " true ones");
  if (truth.size() < 2) throw std::invalid_argument("trajectory error: fewer than 2 poses");
  TrajectoryError t;
  t.poses = truth.size();
  std::vector<double> along(truth.size(), 0.0);
  for (std::size_t i = 1; i < truth.size(); ++i)
    along[i] = along[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
  t.path_m = along.back();
  Eigen::Matrix3Xd src(3, truth.size()), dst(3, truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = estimate[i].translation();
    dst.col(static_cast<Eigen::Index>(i)) = truth[i].translation();
  }
  const Pose3 best(Eigen::umeyama(src, dst, false));
  t.ate_aligned_m = rmse(estimate, truth, best);
  t.ate_first_m = rmse(estimate, truth, truth.front() * estimate.front().inverse());
  for (const double length : lengths_m) t.relative.push_back(relative_error(estimate, truth, along, length));
  return t;
}

}  // namespace esoc::eval
