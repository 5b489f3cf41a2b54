#include "core/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace esoc {
namespace {

constexpr double kFirstMs = 1e-3;  // the first bin's lower edge

}  // namespace

void LatencyHistogram::add(double ms) {
  if (!std::isfinite(ms)) ms = 0;  // a clock that failed: counted, not lost
  std::size_t bin = 0;
  if (ms >= kFirstMs) {
    const double at = std::log2(ms / kFirstMs) * kPerDoubling;
    bin = at >= kPerDoubling * kDoublings ? bins_.size() - 1 : 1 + static_cast<std::size_t>(at);
  }
  ++bins_[bin];
  min_ = count_ == 0 ? ms : std::min(min_, ms);
  max_ = count_ == 0 ? ms : std::max(max_, ms);
  sum_ += ms;
  ++count_;
}

double LatencyHistogram::quantile(double p) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  std::size_t bin = 0;
  for (; bin + 1 < bins_.size(); ++bin)
    if ((seen += bins_[bin]) >= std::max<std::uint64_t>(rank, 1)) break;
  if (bin == 0) return min_;
  if (bin == bins_.size() - 1) return max_;
  // The bin's geometric middle: half a bin from any value in it.
  const double mid = kFirstMs * std::exp2((static_cast<double>(bin - 1) + 0.5) / kPerDoubling);
  return std::clamp(mid, min_, max_);
}

LatencyStats LatencyHistogram::stats() const {
  LatencyStats s;
  s.count = count_;
  if (count_ == 0) return s;
  s.mean = sum_ / static_cast<double>(count_);
  s.p50 = quantile(0.50);
  s.p95 = quantile(0.95);
  s.max = max_;
  return s;
}

LatencyStats latency_stats(const std::vector<double>& ms) {
  LatencyStats s;
  s.count = ms.size();
  if (ms.empty()) return s;
  std::vector<double> v = ms;
  std::sort(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  auto rank = [&](double p) { return v[static_cast<std::size_t>(std::ceil(p * v.size())) - 1]; };
  s.p50 = rank(0.50);
  s.p95 = rank(0.95);
  s.max = v.back();
  return s;
}

}  // namespace esoc
