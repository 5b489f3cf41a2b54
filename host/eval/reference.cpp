#include "eval/reference.hpp"

#include <algorithm>
#include <limits>

#include "core/gate.hpp"
#include "core/sweep_deskew.hpp"
#include "eval/nearest.hpp"

namespace esoc::eval {

void accumulate(ScanSource& scans, const Params& params, const std::vector<Placement>& into) {
  const double r2 = params.scan.max_range_m * params.scan.max_range_m;
  // Each placement's scans prepared as the pipeline prepares them, deskewed
  // under its own poses' steps when it is to be.
  std::vector<SweepDeskew> sweeps;
  for (const Placement& to : into) {
    ScanParams scan = params.scan;
    if (!to.deskewed) scan.deskew = Deskew::Off;
    sweeps.emplace_back(scan);
  }
  Scan scan;
  double last_time = std::numeric_limits<double>::quiet_NaN();
  while (scans.next(scan)) {
    const std::size_t i = scan.index;
    const double time = scan.has_time ? scan.time : std::numeric_limits<double>::quiet_NaN();
    const double step_s = time - last_time;  // NaN unless both are known
    last_time = time;
    const std::vector<float>* point_times = scan.point_times.empty() ? nullptr : &scan.point_times;
    for (std::size_t j = 0; j < into.size(); ++j) {
      const Placement& to = into[j];
      std::optional<Pose3> step;
      if (i > 0) step = to.poses.at(i - 1).inverse() * to.poses.at(i);
      CropCounts crop;
      Deskewed deskewed = Deskewed::No;
      const std::vector<float>& xyz = sweeps[j].prepare(scan.xyz, point_times, step, step_s, &crop, &deskewed);
      for (std::size_t k = 0; k + 2 < xyz.size(); k += 3) {
        const Eigen::Vector3d p(xyz[k], xyz[k + 1], xyz[k + 2]);
        if (!p.allFinite() || p.squaredNorm() > r2 || p.z() < params.scan.floor_z_m) continue;
        const Eigen::Vector3d w = to.poses.at(i) * p;
        to.grid.add(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
      }
    }
  }
}

std::vector<std::size_t> mapped_scans(const std::vector<Pose3>& odometry, const Params& params) {
  Gate gate(params.gate);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < odometry.size(); ++i) {
    const Outcome o = gate.decide(planar(odometry[i]));
    if (o == Outcome::Init || o == Outcome::Integrated) out.push_back(i);
  }
  return out;
}

std::vector<float> within_range(const std::vector<float>& cloud, const std::vector<Eigen::Vector3d>& positions,
                                double range) {
  std::vector<float> centres;
  for (const auto& p : positions) centres.insert(centres.end(), {float(p.x()), float(p.y()), float(p.z())});
  const Nearest near(centres);
  std::vector<float> out;
  for (std::size_t i = 0; i + 2 < cloud.size(); i += 3)
    if (near.distance(cloud[i], cloud[i + 1], cloud[i + 2]) <= range)
      out.insert(out.end(), {cloud[i], cloud[i + 1], cloud[i + 2]});
  return out;
}

}  // namespace esoc::eval
