#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace esoc::sim {
namespace {

Box box(double x0, double y0, double x1, double y1, double height) {
  return {Eigen::Vector3d(x0, y0, 0.0), Eigen::Vector3d(x1, y1, height)};
}

// Slab test; the entry distance, or infinity when the ray misses or enters
// no nearer than `nearest` (a hit already found).
double hit_box(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double nearest) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double near = (b.min[a] - o[a]) / d[a], far = (b.max[a] - o[a]) / d[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1 || t0 >= nearest) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Distance to the surface of an axis-aligned box, from inside or outside.
double box_surface_distance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& p) {
  const Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  if (outside.maxCoeff() > 0) return outside.norm();
  return (p - lo).cwiseMin(hi - p).minCoeff();
}

}  // namespace

World furnished_room(std::uint64_t seed) {
  World w;
  w.room = Eigen::Vector3d(7.0, 5.0, 2.5);
  w.boxes = {
      box(0.0, 0.0, 0.45, 1.8, 1.9),  // shelf, west wall
      box(0.0, 3.4, 0.6, 5.0, 0.9),   // sideboard, north-west corner
      box(2.0, 4.4, 4.2, 5.0, 0.8),   // sofa, north wall
      box(6.4, 0.5, 7.0, 2.5, 0.75),  // desk, east wall
      box(5.2, 0.0, 6.2, 0.5, 1.2),   // cabinet, south wall
      box(1.0, 0.0, 1.6, 0.4, 0.5),   // box, south wall
      box(3.0, 2.2, 4.0, 2.8, 0.75),  // table in the middle of the loop
      box(6.6, 4.4, 7.0, 5.0, 2.0),   // wardrobe, north-east corner
  };
  // Clutter: small boxes along the walls, placed by the seed.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> along(0.3, 0.7), size(0.15, 0.4), height(0.2, 0.6);
  const double spans[4][2] = {{1.8, 5.0}, {0.8, 3.2}, {1.8, 5.0}, {0.8, 3.2}};
  for (int wall = 0; wall < 4; ++wall) {
    const double s = size(rng), h = height(rng);
    const double at = spans[wall][0] + along(rng) * (spans[wall][1] - spans[wall][0]);
    switch (wall) {
      case 0: w.boxes.push_back(box(at, 0.55, at + s, 0.55 + s, h)); break;               // south
      case 1: w.boxes.push_back(box(6.0 - s, at, 6.0, at + s, h)); break;                 // east
      case 2: w.boxes.push_back(box(at, 4.3 - s, at + s, 4.3, h)); break;                 // north
      case 3: w.boxes.push_back(box(0.6, at, 0.6 + s, at + s, h)); break;                 // west
    }
  }
  return w;
}

double cast_ray(const World& world, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {  // the room's six faces, seen from inside
    if (d[a] > 1e-12) t = std::min(t, (world.room[a] - o[a]) / d[a]);
    if (d[a] < -1e-12) t = std::min(t, -o[a] / d[a]);
  }
  return cast_ray_at_boxes(world.boxes, o, d, t);
}

double cast_ray_at_boxes(const std::vector<Box>& boxes, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                         double nearest) {
  for (const auto& b : boxes) nearest = std::min(nearest, hit_box(b, o, d, nearest));
  return nearest;
}

double surface_distance(const World& world, const Eigen::Vector3d& p) {
  double d = box_surface_distance(Eigen::Vector3d::Zero(), world.room, p);
  for (const auto& b : world.boxes) d = std::min(d, box_surface_distance(b.min, b.max, p));
  return d;
}

}  // namespace esoc::sim
