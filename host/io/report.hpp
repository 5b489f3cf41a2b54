// The JSON report of a mapping run (--report FILE).
#pragma once

#include <ostream>
#include <string>

#include "core/pipeline.hpp"
#include "core/summary.hpp"

namespace esoc {

struct RunInfo {
  std::string input, backend, device, frame;
  Params params;
};

// The report streamed while the run goes on: the run's facts first, one
// line per scan record as it comes, the totals and latency statistics last.
class ReportWriter {
 public:
  ReportWriter(std::ostream& out, const RunInfo& info);
  void add(const ScanRecord& r);
  // `skipped`: the inputs the source skipped, by reason (ScanSource::skipped).
  void finish(const Summary& summary, const std::vector<std::pair<std::string, std::size_t>>& skipped = {});

 private:
  std::ostream& out_;
  bool registration_;
  std::size_t scans_ = 0;
};

}  // namespace esoc
