// Totals and latency statistics over a run's scan records, accumulated scan
// by scan in constant memory (a run may last a day).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/latency_histogram.hpp"
#include "core/pipeline.hpp"

namespace esoc {

// Every drop counter of one scan by name, in report order.
std::vector<std::pair<std::string, std::uint64_t>> drop_counts(const Counters& c);

// Over the scans registration ran on.
struct RegistrationTotals {
  std::size_t scans = 0, iterations = 0, correspondences = 0, odometry_jumps = 0, other_starts = 0;
  double correction_m = 0, correction_deg = 0, residual_sum_m = 0;
  std::map<std::string, std::size_t> fallbacks;  // by reason
  std::map<std::string, std::size_t> unconverged;  // aligned but not mapped, by reason
};

struct Summary {
  std::map<std::string, std::size_t> outcomes;             // scans per outcome
  std::map<std::string, LatencyStats> latency;             // per outcome that ran stages
  std::vector<std::pair<std::string, std::uint64_t>> drops;  // summed over the run
  std::uint64_t points_in = 0;
  std::uint64_t points_scoped = 0;  // points the scope limiter took, over the scans it ran on
  std::uint32_t map_size = 0;
  std::map<std::string, std::size_t> deskewed;  // scans deskewed, by where their times came from
  // Scans whose odometry stepped beyond the platform (without registration):
  // how many, and the first few.
  std::size_t implausible_steps = 0;
  std::vector<std::size_t> implausible_scans;
  RegistrationTotals registration;
  std::size_t scans() const;
};

// A parameter that dropped most of a run's points: the scope limiter's range
// when it left under a tenth of the finite points it was given, the floor
// cut when it took more than half of the points in scope. `param` is the
// table's name ("range", "floor").
struct StarvingParam {
  std::string param;
  std::uint64_t dropped = 0, of = 0;
};
std::vector<StarvingParam> starving_params(const Summary& s);
// What each of those did, one sentence each, naming its flag and what to
// change.
std::vector<std::string> starving_notes(const Summary& s, const Params& params);

class SummaryBuilder {
 public:
  SummaryBuilder();
  void add(const ScanRecord& r);
  Summary summary() const;
  // The totals so far without the latency statistics (no work to make).
  const Summary& counts() const { return totals_; }

 private:
  Summary totals_;  // all but the latency
  std::map<std::string, LatencyHistogram> latency_;
};

Summary summarize(const std::vector<ScanRecord>& records);

}  // namespace esoc
