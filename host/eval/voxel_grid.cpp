#include "voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace esoc::eval {
namespace {

constexpr long long kHalfRange = 1LL << 20;  // 21 bits per axis in the key

std::uint64_t axis_key(double v, double leaf) {
  const double cell = std::floor(v / leaf);
  if (cell < -kHalfRange || cell >= kHalfRange)
    throw std::out_of_range("point at " + std::to_string(v) + " m is outside the voxel grid's +-" +
                            std::to_string(kHalfRange * leaf) + " m");
  return static_cast<std::uint64_t>(static_cast<long long>(cell) + kHalfRange);
}

}  // namespace

VoxelAverage::VoxelAverage(double leaf) : leaf_(leaf) {
  if (!(leaf > 0)) throw std::invalid_argument("voxel leaf size must be positive");
}

void VoxelAverage::add(float x, float y, float z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return;
  const std::uint64_t key = axis_key(x, leaf_) << 42 | axis_key(y, leaf_) << 21 | axis_key(z, leaf_);
  Sum& s = sums_[key];
  s.x += x;
  s.y += y;
  s.z += z;
  ++s.n;
}

std::vector<float> VoxelAverage::centroids() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(sums_.size());
  for (const auto& kv : sums_) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  std::vector<float> out;
  out.reserve(3 * keys.size());
  for (const auto k : keys) {
    const Sum& s = sums_.at(k);
    const double n = static_cast<double>(s.n);
    out.insert(out.end(), {static_cast<float>(s.x / n), static_cast<float>(s.y / n), static_cast<float>(s.z / n)});
  }
  return out;
}

std::vector<float> voxel_average(const std::vector<float>& xyz, double leaf) {
  VoxelAverage grid(leaf);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) grid.add(xyz[i], xyz[i + 1], xyz[i + 2]);
  return grid.centroids();
}

}  // namespace esoc::eval
