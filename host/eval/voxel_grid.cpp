#include "eval/voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/esoc_hash.h"

namespace esoc::eval {
namespace {

// Keys as the hash engine's (esoc_hash.h): 21 bits per axis, all ones empty.
constexpr long long kHalfRange = ESOC_KEY_HALF;
constexpr std::uint64_t kEmpty = ESOC_EMPTY_KEY;

std::uint64_t axis_key(double v, double leaf) {
  const double cell = std::floor(v / leaf);
  if (cell < -kHalfRange || cell >= kHalfRange)
    throw std::out_of_range("point at " + std::to_string(v) + " m is outside the voxel grid's +-" +
                            std::to_string(kHalfRange * leaf) + " m");
  return static_cast<std::uint64_t>(static_cast<long long>(cell) + kHalfRange);
}

// The slot holding `key` in `keys`, or the empty one where it goes: linear
// probing from the hash engine's key mix (keys of neighbouring cells differ
// in few low bits of each axis field, which a power-of-two table would
// collide).
std::size_t slot_of(const std::vector<std::uint64_t>& keys, std::uint64_t key) {
  const std::size_t mask = keys.size() - 1;
  std::size_t i = static_cast<std::size_t>(esoc_key_hash(key)) & mask;
  while (keys[i] != key && keys[i] != kEmpty) i = (i + 1) & mask;
  return i;
}

}  // namespace

VoxelAverage::VoxelAverage(double leaf) : leaf_(leaf), keys_(1024, kEmpty), sums_(1024) {
  if (!(leaf > 0)) throw std::invalid_argument("voxel leaf size must be positive");
}

void VoxelAverage::grow() {
  std::vector<std::uint64_t> keys(2 * keys_.size(), kEmpty);
  std::vector<Sum> sums(keys.size());
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == kEmpty) continue;
    const std::size_t j = slot_of(keys, keys_[i]);
    keys[j] = keys_[i];
    sums[j] = sums_[i];
  }
  keys_.swap(keys);
  sums_.swap(sums);
}

void VoxelAverage::add(float x, float y, float z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return;
  const std::uint64_t key = axis_key(x, leaf_) << 42 | axis_key(y, leaf_) << 21 | axis_key(z, leaf_);
  if (2 * (used_ + 1) > keys_.size()) grow();  // at most half full, so probes stay short
  const std::size_t i = slot_of(keys_, key);
  if (keys_[i] == kEmpty) {
    keys_[i] = key;
    ++used_;
  }
  Sum& s = sums_[i];
  s.x += x;
  s.y += y;
  s.z += z;
  ++s.n;
}

std::vector<float> VoxelAverage::centroids() const {
  std::vector<std::size_t> order;
  order.reserve(used_);
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] != kEmpty) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys_[a] < keys_[b]; });
  std::vector<float> out;
  out.reserve(3 * order.size());
  for (const auto i : order) {
    const Sum& s = sums_[i];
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
