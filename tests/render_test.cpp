// Top-down pictures: the map drawn above a strip with a scale bar of a round
// length and the height ramp.
#include <gtest/gtest.h>

#include "render/legend.hpp"
#include "render/raster.hpp"

namespace esoc::render {
namespace {

TEST(Render, TheScaleBarHasARoundLength) {
  EXPECT_EQ(round_length(0.9), 0.5);
  EXPECT_EQ(round_length(1.0), 1.0);
  EXPECT_EQ(round_length(3.7), 2.0);
  EXPECT_EQ(round_length(7.5), 5.0);
  EXPECT_EQ(round_length(42.0), 20.0);
}

TEST(Render, TheStripBelowTheMapHoldsTheScaleBarAndTheHeightRamp) {
  TopDown scene;
  scene.map = {0, 0, 0, 4, 3, 2, 2, 1, 1};
  scene.max_pixels = 400;
  const Image img = draw(scene);
  ASSERT_GE(img.height, kLegendHeight);
  auto at = [&](int u, int v) { return &img.rgb[3 * (std::size_t(v) * img.width + u)]; };
  std::size_t black = 0, ramp_low = 0, ramp_high = 0;
  std::uint8_t low[3], high[3];
  height_colour(0, low);
  height_colour(1, high);
  for (int v = img.height - kLegendHeight; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const std::uint8_t* p = at(u, v);
      black += p[0] == 0 && p[1] == 0 && p[2] == 0;
      ramp_low += std::equal(p, p + 3, low);
      ramp_high += std::equal(p, p + 3, high);
    }
  EXPECT_GT(black, 100u);  // the bar, its ticks and the labels
  EXPECT_GT(ramp_low, 0u);
  EXPECT_GT(ramp_high, 0u);
  // No map point is drawn into the strip: the top of it stays white.
  for (int u = 0; u < img.width; ++u) EXPECT_EQ(at(u, img.height - kLegendHeight)[0], 255) << u;
}

}  // namespace
}  // namespace esoc::render
