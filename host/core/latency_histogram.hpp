// Latency statistics in constant memory, for runs of any length: a fixed
// histogram of logarithmic bins (64 per doubling, from 1 us to 2^30 us), so
// that a percentile is within half a bin, 0.55 %, of the exact nearest-rank
// value, and the mean, min and max are exact.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace esoc {

struct LatencyStats {
  std::size_t count = 0;
  double mean = 0, p50 = 0, p95 = 0, max = 0;  // milliseconds
};

class LatencyHistogram {
 public:
  void add(double ms);
  LatencyStats stats() const;
  // The nearest-rank `p` quantile (0 < p <= 1), clamped to [min, max].
  double quantile(double p) const;
  std::size_t count() const { return count_; }

 private:
  static constexpr int kPerDoubling = 64, kDoublings = 30;
  std::array<std::uint64_t, kPerDoubling * kDoublings + 2> bins_{};  // + below the first, above the last
  std::size_t count_ = 0;
  double sum_ = 0, min_ = 0, max_ = 0;
};

// Exact nearest-rank statistics of a bounded window (the live node's recent scans).
LatencyStats latency_stats(const std::vector<double>& ms);

}  // namespace esoc
