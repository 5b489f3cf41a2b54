// Run statistics in constant memory: the histogram's percentiles against the
// exact nearest-rank ones.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/latency_histogram.hpp"

namespace esoc {
namespace {

TEST(LatencyHistogram, PercentilesAreWithinHalfABinOfTheExactOnes) {
  std::mt19937_64 rng(15);
  std::lognormal_distribution<double> ms(0.5, 1.2);  // 0.05 ms .. 100 ms, a long tail
  for (const std::size_t n : {1u, 2u, 7u, 100u, 100000u}) {
    LatencyHistogram h;
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) {
      v.push_back(ms(rng));
      h.add(v.back());
    }
    const LatencyStats exact = latency_stats(v), approx = h.stats();
    EXPECT_EQ(approx.count, n);
    EXPECT_NEAR(approx.mean, exact.mean, 1e-9 * exact.mean) << n;
    EXPECT_EQ(approx.max, exact.max) << n;
    EXPECT_NEAR(approx.p50, exact.p50, 0.0055 * exact.p50) << n;
    EXPECT_NEAR(approx.p95, exact.p95, 0.0055 * exact.p95) << n;
  }
}

TEST(LatencyHistogram, EdgesAreClampedToTheSeenValues) {
  LatencyHistogram h;
  EXPECT_EQ(h.stats().count, 0u);
  EXPECT_EQ(h.quantile(0.5), 0.0);
  h.add(0.0);  // below the first bin
  h.add(1e-4);
  h.add(1e7);  // beyond the last (2.8 hours)
  h.add(std::nan(""));  // counted as 0
  EXPECT_EQ(h.count(), 4u);
  EXPECT_EQ(h.quantile(0.25), 0.0);
  EXPECT_EQ(h.quantile(1.0), 1e7);
  EXPECT_EQ(h.stats().max, 1e7);
}

TEST(LatencyHistogram, ASingleValueIsExact) {
  LatencyHistogram h;
  h.add(3.14159);
  EXPECT_EQ(h.stats().p50, 3.14159);
  EXPECT_EQ(h.stats().p95, 3.14159);
}

}  // namespace
}  // namespace esoc
