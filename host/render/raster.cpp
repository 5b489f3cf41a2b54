#include "render/raster.hpp"

#include "render/legend.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace esoc::render {
namespace {

struct Canvas {
  Image& img;
  Eigen::Vector2d origin;  // world (x, y) of pixel (0, height - 1 - reserved)
  double px_per_m;
  int reserved;            // rows at the bottom kept for the legend

  bool pixel(double wx, double wy, int* u, int* v) const {
    *u = static_cast<int>(std::lround((wx - origin.x()) * px_per_m));
    *v = img.height - 1 - reserved - static_cast<int>(std::lround((wy - origin.y()) * px_per_m));
    return *u >= 0 && *v >= 0 && *u < img.width && *v < img.height - reserved;
  }
  void put(int u, int v, const std::uint8_t c[3]) {
    if (u < 0 || v < 0 || u >= img.width || v >= img.height - reserved) return;
    std::copy(c, c + 3, &img.rgb[3 * (std::size_t(v) * img.width + u)]);
  }
  void dot(double wx, double wy, int size, const std::uint8_t c[3]) {
    int u, v;
    pixel(wx, wy, &u, &v);
    for (int du = 0; du < size; ++du)
      for (int dv = 0; dv < size; ++dv) put(u + du - size / 2, v + dv - size / 2, c);
  }
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::uint8_t c[3]) {
    const int steps = std::max(1, static_cast<int>((b - a).norm() * px_per_m * 2));
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (double(i) / steps);
      dot(p.x(), p.y(), 2, c);
    }
  }
  void circle(const Eigen::Vector2d& centre, double r, const std::uint8_t c[3]) {
    const int steps = std::max(16, static_cast<int>(2 * M_PI * r * px_per_m));
    for (int i = 0; i < steps; ++i) {
      const double a = 2 * M_PI * i / steps;
      dot(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a), 1, c);
    }
  }
};

}  // namespace

void height_colour(double t, std::uint8_t rgb[3]) {
  // A short perceptual ramp: dark blue, teal, green, yellow.
  static const double stops[4][3] = {{40, 40, 140}, {30, 140, 150}, {90, 190, 80}, {250, 230, 40}};
  t = std::clamp(t, 0.0, 1.0) * 3.0;
  const int i = std::min(2, static_cast<int>(t));
  const double f = t - i;
  for (int k = 0; k < 3; ++k) rgb[k] = static_cast<std::uint8_t>(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]));
}

Image draw(const TopDown& s) {
  if (s.map.size() < 3) throw std::invalid_argument("the map is empty: nothing to draw");
  const std::size_t n = s.map.size() / 3;
  Eigen::Vector2d lo(s.map[0], s.map[1]), hi = lo;
  float zlo = s.map[2], zhi = s.map[2];
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p(s.map[3 * i], s.map[3 * i + 1]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    zlo = std::min(zlo, s.map[3 * i + 2]);
    zhi = std::max(zhi, s.map[3 * i + 2]);
  }
  for (const auto& p : s.trajectory) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double margin = 0.3;
  lo.array() -= margin;
  hi.array() += margin;
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const double px_per_m = s.max_pixels / span;
  Image img;
  img.width = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) * px_per_m)));
  img.height = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) * px_per_m)));
  img.height += kLegendHeight;  // the strip below the map
  img.rgb.assign(3 * std::size_t(img.width) * img.height, 255);
  Canvas c{img, lo, px_per_m, kLegendHeight};

  // Low points first, so that the tops of things stay visible.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.map[3 * a + 2] < s.map[3 * b + 2]; });
  const int dot = std::max(2, static_cast<int>(std::lround(0.04 * px_per_m)));
  for (const std::size_t i : order) {
    std::uint8_t rgb[3];
    height_colour(zhi > zlo ? (s.map[3 * i + 2] - zlo) / (zhi - zlo) : 0.5, rgb);
    c.dot(s.map[3 * i], s.map[3 * i + 1], dot, rgb);
  }
  const std::uint8_t red[3] = {210, 30, 30}, grey[3] = {120, 120, 120};
  for (const auto& centre : s.scope_centres) c.circle(centre, s.scope_radius_m, grey);
  for (std::size_t i = 1; i < s.trajectory.size(); ++i) c.line(s.trajectory[i - 1], s.trajectory[i], red);
  draw_legend(img, px_per_m, zlo, zhi);
  return img;
}

}  // namespace esoc::render
