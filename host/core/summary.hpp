// Totals and latency statistics over a run's scan records.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline.hpp"

namespace esoc {

// Every drop counter of one scan by name, in report order.
std::vector<std::pair<std::string, std::uint64_t>> drop_counts(const Counters& c);

struct LatencyStats {
  std::size_t count = 0;
  double mean = 0, p50 = 0, p95 = 0, max = 0;  // milliseconds
};

// Nearest-rank percentiles of the host latency.
LatencyStats latency_stats(const std::vector<double>& ms);

struct Summary {
  std::map<std::string, std::size_t> outcomes;             // scans per outcome
  std::map<std::string, LatencyStats> latency;             // per outcome that ran stages
  std::vector<std::pair<std::string, std::uint64_t>> drops;  // summed over the run
  std::uint64_t points_in = 0;
  std::uint32_t map_size = 0;
};

Summary summarize(const std::vector<ScanRecord>& records);

}  // namespace esoc
