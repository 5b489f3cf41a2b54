#include "sim/lidar.hpp"

#include <cmath>
#include <vector>

#include "core/pose_track.hpp"

namespace esoc::sim {

Lidar sixty_four_beams() {
  Lidar l;
  l.beams = 64;
  l.lowest_deg = -24.8;
  l.step_deg = 26.8 / 63;
  l.azimuth_steps = 2000;
  l.max_range_m = 120.0;
  return l;
}

std::vector<Box> car_body() {
  return {{Eigen::Vector3d(-1.2, -0.8, -1.73), Eigen::Vector3d(0.8, 0.8, -0.35)},
          {Eigen::Vector3d(0.8, -0.8, -1.73), Eigen::Vector3d(2.3, 0.8, -0.85)}};
}

std::vector<float> scan(const World& world, const Sweep& sweep, const Lidar& sensor, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sensor.range_noise_m);
  std::vector<float> xyz;
  xyz.reserve(std::size_t(3) * sensor.beams * sensor.azimuth_steps);
  const bool moves = sweep.first.matrix() != sweep.last.matrix();
  // The beams' elevations are the same at every azimuth: the reported ones,
  // and the ones they fire at.
  std::vector<double> cos_el(sensor.beams), sin_el(sensor.beams), cos_fired(sensor.beams), sin_fired(sensor.beams);
  for (int b = 0; b < sensor.beams; ++b) {
    const double el = (sensor.lowest_deg + sensor.step_deg * b) * M_PI / 180.0;
    const double fired = el + sensor.elevation_error_deg * M_PI / 180.0;
    cos_el[b] = std::cos(el);
    sin_el[b] = std::sin(el);
    cos_fired[b] = std::cos(fired);
    sin_fired[b] = std::sin(fired);
  }
  for (int a = 0; a < sensor.azimuth_steps; ++a) {
    const double az = 2.0 * M_PI * a / sensor.azimuth_steps;
    const double cos_az = std::cos(az), sin_az = std::sin(az);
    const Pose3 pose =
        moves ? interpolate(sweep.first, sweep.last, static_cast<double>(a) / (sensor.azimuth_steps - 1)) : sweep.first;
    for (int b = 0; b < sensor.beams; ++b) {
      const Eigen::Vector3d beam(cos_fired[b] * cos_az, cos_fired[b] * sin_az, sin_fired[b]);
      double range = cast_ray(world, pose.translation(), pose.linear() * beam);
      range = cast_ray_at_boxes(sensor.body, Eigen::Vector3d::Zero(), beam, range);  // the body, in its own frame
      if (sensor.range_noise_m > 0) range += noise(rng);
      if (!(range > 0 && range <= sensor.max_range_m)) continue;
      const Eigen::Vector3d p = Eigen::Vector3d(cos_el[b] * cos_az, cos_el[b] * sin_az, sin_el[b]) * range;
      xyz.insert(xyz.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
    }
  }
  return xyz;
}

}  // namespace esoc::sim
