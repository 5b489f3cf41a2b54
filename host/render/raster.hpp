// A top-down picture of a map: points coloured by height, the trajectory, and
// the scope circle at a few poses. Pixels only; writing a file is io/png.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace esoc::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, top row first
};

struct TopDown {
  std::vector<float> map;                     // packed xyz, world frame
  std::vector<Eigen::Vector2d> trajectory;    // sensor positions, world frame
  std::vector<Eigen::Vector2d> scope_centres; // where to draw the scope circle
  double scope_radius_m = 0;
  int max_pixels = 900;                       // the longer side
};

// Throws std::invalid_argument for an empty map.
Image draw(const TopDown& scene);

// The colour for a height fraction t in [0, 1] (blue, low, to yellow, high).
void height_colour(double t, std::uint8_t rgb[3]);

}  // namespace esoc::render
