#include "summary.hpp"

#include <algorithm>
#include <cmath>

namespace esoc {

std::vector<std::pair<std::string, std::uint64_t>> drop_counts(const Counters& c) {
  std::uint64_t quadrant = 0, voxel = 0;
  for (int q = 0; q < 4; ++q) {
    quadrant += c[ESOC_C_QUAD_DROP + q];
    voxel += c[ESOC_C_VOXEL_DROP + q];
  }
  return {{"nonfinite", c[ESOC_C_NONFINITE]},     {"out_of_range", c[ESOC_C_OUT_OF_RANGE]},
          {"input_capacity", c[ESOC_C_INPUT_CAP]}, {"floor", c[ESOC_C_FLOOR]},
          {"quadrant_capacity", quadrant},         {"voxel_capacity", voxel},
          {"map_capacity", c[ESOC_C_MAP_DROP]},    {"key_range", c[ESOC_C_KEY_RANGE]},
          {"sparse_voxel", c[ESOC_C_SPARSE]}};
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

Summary summarize(const std::vector<ScanRecord>& records) {
  Summary s;
  std::map<std::string, std::vector<double>> latencies;
  for (const auto& r : records) {
    const std::string o = outcome_name(r.outcome);
    ++s.outcomes[o];
    s.points_in += r.points_in;
    if (r.outcome != Outcome::Skipped) latencies[o].push_back(r.latency_ms);
    const auto d = drop_counts(r.counters);
    if (s.drops.empty()) s.drops = d;
    else
      for (std::size_t i = 0; i < d.size(); ++i) s.drops[i].second += d[i].second;
    s.map_size = r.map_size;
  }
  if (s.drops.empty()) s.drops = drop_counts(Counters{});
  for (const auto& [o, v] : latencies) s.latency[o] = latency_stats(v);
  return s;
}

}  // namespace esoc
