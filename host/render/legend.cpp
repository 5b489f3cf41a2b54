#include "render/legend.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace esoc::render {
namespace {

// 3 columns x 5 rows per glyph, one row per 3 bits, top row first.
struct Glyph {
  char c;
  unsigned char rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'m', {0, 0, 7, 7, 5}}, {' ', {0, 0, 0, 0, 0}},
};
constexpr int kScale = 2;  // font pixels per glyph bit

void put(Image& img, int u, int v, const std::uint8_t c[3]) {
  if (u < 0 || v < 0 || u >= img.width || v >= img.height) return;
  std::memcpy(&img.rgb[3 * (std::size_t(v) * img.width + u)], c, 3);
}

void fill(Image& img, int u0, int v0, int w, int h, const std::uint8_t c[3]) {
  for (int v = v0; v < v0 + h; ++v)
    for (int u = u0; u < u0 + w; ++u) put(img, u, v, c);
}

// Returns the u after the text.
int text(Image& img, int u, int v, const char* s, const std::uint8_t c[3]) {
  for (; *s; ++s) {
    for (const Glyph& g : kFont) {
      if (g.c != *s) continue;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g.rows[row] & (4 >> col)) fill(img, u + col * kScale, v + row * kScale, kScale, kScale, c);
    }
    u += 4 * kScale;
  }
  return u;
}

}  // namespace

double round_length(double max_m) {
  const double p = std::pow(10.0, std::floor(std::log10(max_m)));
  for (const double f : {5.0, 2.0, 1.0})
    if (f * p <= max_m) return f * p;
  return p;
}

void draw_legend(Image& img, double px_per_m, float z_low, float z_high) {
  const std::uint8_t black[3] = {0, 0, 0};
  const int top = img.height - kLegendHeight, base = top + 4;
  fill(img, 0, top, img.width, kLegendHeight, (const std::uint8_t[3]){255, 255, 255});
  // Scale bar: a round length of at most a quarter of the width.
  const double metres = round_length(0.25 * img.width / px_per_m);
  const int bar = static_cast<int>(std::lround(metres * px_per_m));
  fill(img, 8, base + 6, bar, 3, black);
  fill(img, 8, base, 2, 12, black);
  fill(img, 8 + bar - 2, base, 2, 12, black);
  char label[32];
  std::snprintf(label, sizeof(label), "%g m", metres);
  text(img, 8 + bar + 6, base + 3, label, black);
  // Below it the height ramp between the lowest and highest map heights.
  char low[32], high[32];
  std::snprintf(low, sizeof(low), "%.2f", z_low);
  std::snprintf(high, sizeof(high), "%.2f m", z_high);
  const int ramp = 100, row = base + 20;
  const int u = text(img, 8, row + 3, low, black) + 4;
  for (int i = 0; i < ramp; ++i) {
    std::uint8_t rgb[3];
    height_colour(double(i) / (ramp - 1), rgb);
    fill(img, u + i, row, 1, 14, rgb);
  }
  text(img, u + ramp + 8, row + 3, high, black);
}

}  // namespace esoc::render
