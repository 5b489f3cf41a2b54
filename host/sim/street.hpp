// A simulated street for a car: a straight road between blocks of
// buildings with gaps, parked cars, poles and trees along it, and a drive
// down it at up to 10 m/s. What the robot's room is for the RS-16, this is
// for a car's 64-beam LiDAR mapped at 30 m from its scans alone.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose.hpp"
#include "sim/world.hpp"

namespace esoc::sim {

// A 150 m street along x: the road y in [13, 27], the facades at y 7-10 and
// 30-33 (each block's setback), the "room" its far ends and the blocks'
// back walls. The blocks, the gaps between them and the clutter are placed
// by `seed`.
World street(std::uint64_t seed);

// 83 m down the street's right lane at 10 Hz, the LiDAR 1.73 m above the
// road: 4 m/s accelerating to 10 m/s over 3 s, 4 s at 10 m/s, slowing to
// 6 m/s over 2.75 s (scans 0.4-1 m apart), with a change of lane (2.5 m
// over 25 m) while at speed.
std::vector<Pose3> drive_down_street();

// `street` with its traffic at scan `scan` of `drive` (LiDAR poses 1.73 m
// above the road): a car 8 m ahead of the driven one and a car 10 m behind
// it, each at its speed and in its lane (a convoy: still in the LiDAR's
// frame), and six cars oncoming in the far lane at 10 m/s, 25 m apart;
// boxes of 4.5 x 1.8 x 1.5 m. For the scans only: the world file keeps the
// street that stands still.
World with_traffic(World street, const std::vector<Pose3>& drive, std::size_t scan);

}  // namespace esoc::sim
