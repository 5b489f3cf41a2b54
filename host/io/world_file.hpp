// The simulator's world description (world.txt): the ground truth that
// `evaluate` measures a map against.
//   room X Y Z                 interior [0,X] x [0,Y] x [0,Z], metres
//   box x0 y0 z0 x1 y1 z1      one line per box
#pragma once

#include <string>

#include "sim/world.hpp"

namespace esoc {

void write_world(const std::string& path, const sim::World& world);

// Throws naming the file and line of a malformed description.
sim::World read_world(const std::string& path);

}  // namespace esoc
