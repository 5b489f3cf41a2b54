// The JSON report of a mapping run (--report FILE).
#pragma once

#include <string>
#include <vector>

#include "pipeline.hpp"

namespace esoc {

struct RunInfo {
  std::string input, backend, device, frame;
  Params params;
};

// Writes the per-scan records, totals and latency statistics, atomically.
void write_report(const std::string& path, const RunInfo& info, const std::vector<ScanRecord>& records);

}  // namespace esoc
