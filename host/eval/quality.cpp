#include "eval/quality.hpp"

#include <stdexcept>

#include "eval/nearest.hpp"

namespace esoc::eval {

CloudQuality assess(const std::vector<float>& map, const SurfaceDistance& truth, const std::vector<float>& observed,
                    const QualityOptions& options) {
  if (map.size() < 3) throw std::invalid_argument("the map is empty: there is nothing to evaluate");
  if (observed.size() < 3) throw std::invalid_argument("the observed surface is empty: coverage is undefined");
  CloudQuality q;
  q.points = map.size() / 3;
  const Nearest near_map(map);
  std::size_t errors = 0;
  double error_sum = 0, spacing_sum = 0;
  q.min = q.max = Eigen::Vector3f(map[0], map[1], map[2]);
  for (std::size_t i = 0; i < q.points; ++i) {
    const Eigen::Vector3f p(map[3 * i], map[3 * i + 1], map[3 * i + 2]);
    q.min = q.min.cwiseMin(p);
    q.max = q.max.cwiseMax(p);
    const double d = truth(p.cast<double>());
    error_sum += d;
    errors += d > options.error_threshold_m;
    if (q.points > 1) spacing_sum += near_map.distance(p.x(), p.y(), p.z(), true);
  }
  q.error_share = static_cast<double>(errors) / q.points;
  q.mean_error_m = error_sum / q.points;
  q.mean_spacing_m = q.points > 1 ? spacing_sum / q.points : 0.0;
  std::size_t covered = 0;
  const std::size_t n = observed.size() / 3;
  for (std::size_t i = 0; i < n; ++i)
    covered += near_map.distance(observed[3 * i], observed[3 * i + 1], observed[3 * i + 2]) <= options.coverage_radius_m;
  q.coverage_share = static_cast<double>(covered) / n;
  return q;
}

}  // namespace esoc::eval
