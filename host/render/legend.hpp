// The strip under a top-down picture: a scale bar of a round length above
// the height ramp with its lowest and highest heights, in a 3x5 pixel font
// (digits, '.', '-', 'm' and space are all it needs).
#pragma once

#include "render/raster.hpp"

namespace esoc::render {

// Pixel rows the strip takes at the bottom of the picture.
constexpr int kLegendHeight = 44;

// Draws the strip into the last kLegendHeight rows of `img`.
void draw_legend(Image& img, double px_per_m, float z_low, float z_high);

// The scale bar's length: 1, 2 or 5 times a power of ten, at most `max_m`.
double round_length(double max_m);

}  // namespace esoc::render
