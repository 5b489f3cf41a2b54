// The simulated world: a furnished room of axis-aligned boxes, and ray casts
// into it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace esoc::sim {

struct Box {
  Eigen::Vector3d min, max;
};

struct World {
  Eigen::Vector3d room;    // interior: [0, room.x] x [0, room.y] x [0, room.z]
  std::vector<Box> boxes;  // furniture, inside the room
};

// A 7 m x 5 m room, 2.5 m high, with furniture along the walls and a table in
// the middle; `seed` adds small clutter along the walls, away from the
// robot's loop (x in [1.5, 5.5], y in [1.5, 3.5]).
World furnished_room(std::uint64_t seed);

// Distance along the unit direction `dir` from `origin` (inside the room) to
// the first surface: a box, a wall, the floor or the ceiling.
double cast_ray(const World& world, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

// Distance along `dir` from `origin` (outside them) to the nearest of
// `boxes`, or `nearest` when none is nearer.
double cast_ray_at_boxes(const std::vector<Box>& boxes, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                         double nearest = std::numeric_limits<double>::infinity());

// Distance from `p` to the nearest surface of the world (a face of a box or
// of the room): the ground truth of a map point's error.
double surface_distance(const World& world, const Eigen::Vector3d& p);

}  // namespace esoc::sim
