#include "eval/reference.hpp"

#include <algorithm>
#include <limits>

#include "core/deskew.hpp"
#include "core/gate.hpp"
#include "core/sensor_crop.hpp"
#include "eval/nearest.hpp"

namespace esoc::eval {

void accumulate(ScanSource& scans, const Params& params, const std::vector<Placement>& into) {
  const double r2 = params.scan.max_range_m * params.scan.max_range_m;
  Scan scan;
  double last_time = std::numeric_limits<double>::quiet_NaN(), shortest = kSweepS;
  std::vector<float> phases, moved;
  while (scans.next(scan)) {
    const std::size_t i = scan.index;
    // As the pipeline deskews from the azimuth, with the poses' own steps.
    const double step_s = scan.has_time ? scan.time - last_time : std::numeric_limits<double>::quiet_NaN();
    if (step_s > 0) shortest = std::min(shortest, step_s);
    last_time = scan.has_time ? scan.time : last_time;
    const double unit = i > 0 && params.scan.deskew == Deskew::Auto ? azimuth_steps_per_sweep(step_s, shortest) : 0.0;
    phases.clear();
    if (unit > 0) phases_from_azimuth(scan.xyz, phases);
    prepare_scan(scan.xyz, params.scan, phases.empty() ? nullptr : &phases);  // what the run saw of the world
    for (const Placement& to : into) {
      const std::vector<float>* xyz = &scan.xyz;
      if (to.deskewed && !phases.empty()) {
        moved = scan.xyz;
        deskew(moved, phases, to.poses.at(i - 1).inverse() * to.poses.at(i), unit);
        xyz = &moved;
      }
      for (std::size_t k = 0; k + 2 < xyz->size(); k += 3) {
        const Eigen::Vector3d p((*xyz)[k], (*xyz)[k + 1], (*xyz)[k + 2]);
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
