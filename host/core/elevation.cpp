#include "core/elevation.hpp"

#include <cfloat>
#include <cmath>

namespace esoc {

void correct_elevation(std::vector<float>& xyz, double deg) {
  if (deg == 0) return;
  const float c = static_cast<float>(std::cos(deg * M_PI / 180.0));
  const float s = static_cast<float>(std::sin(deg * M_PI / 180.0));
  float* p = xyz.data();
  const std::size_t n = xyz.size() / 3;
  // Branch-free, so that it vectorises: the points to keep take a factor of
  // 1 and a height change of 0.
  for (std::size_t i = 0; i < n; ++i) {
    const float x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
    const float r = std::sqrt(x * x + y * y);
    const bool turn = (r > 0) & (r <= FLT_MAX) & (std::fabs(z) <= FLT_MAX);
    // The horizontal radius becomes r c - z s and the height z c + r s (a
    // turn in the plane of r and z); x and y keep their ratio.
    const float k = turn ? c - z * s / r : 1.0f;
    const float dz = turn ? z * (c - 1.0f) + r * s : 0.0f;
    p[3 * i] = x * k;
    p[3 * i + 1] = y * k;
    p[3 * i + 2] = z + dz;
  }
}

}  // namespace esoc
