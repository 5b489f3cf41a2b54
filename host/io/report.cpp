#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "atomic_file.hpp"
#include "param_table.hpp"
#include "summary.hpp"

namespace esoc {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

void write_latency(std::ostream& out, const LatencyStats& s) {
  out << "{\"count\": " << s.count << ", \"mean_ms\": " << number(s.mean) << ", \"p50_ms\": " << number(s.p50)
      << ", \"p95_ms\": " << number(s.p95) << ", \"max_ms\": " << number(s.max) << "}";
}

void write_record(std::ostream& out, const ScanRecord& r) {
  const Counters& c = r.counters;
  out << "    {\"index\": " << r.index << ", \"outcome\": " << quoted(outcome_name(r.outcome))
      << ", \"points_in\": " << r.points_in << ", \"kept\": " << c[ESOC_C_KEPT] << ", \"drops\": {";
  const auto drops = drop_counts(c);
  for (std::size_t i = 0; i < drops.size(); ++i)
    out << (i ? ", " : "") << quoted(drops[i].first) << ": " << drops[i].second;
  out << "}, \"quadrant_points\": [";
  for (int q = 0; q < 4; ++q) out << (q ? ", " : "") << c[ESOC_C_QUAD_COUNT + q];
  out << "], \"quadrant_drops\": [";
  for (int q = 0; q < 4; ++q) out << (q ? ", " : "") << c[ESOC_C_QUAD_DROP + q];
  out << "], \"voxels\": [";
  for (int q = 0; q < 4; ++q) out << (q ? ", " : "") << c[ESOC_C_VOXEL_COUNT + q];
  out << "], \"voxel_drops\": [";
  for (int q = 0; q < 4; ++q) out << (q ? ", " : "") << c[ESOC_C_VOXEL_DROP + q];
  out << "], \"scan_voxels\": " << c[ESOC_C_SCAN_VOXELS] << ", \"map_matched\": " << c[ESOC_C_MAP_MATCHED] << ", \"map_appended\": " << c[ESOC_C_MAP_APPENDED]
      << ", \"map_size\": " << r.map_size << ", \"latency_ms\": " << number(r.latency_ms) << ", \"device_ms\": {";
  bool first = true;
  for (int s = 0; s < kStageCount; ++s) {
    if (r.device_ms[s] < 0) continue;
    out << (first ? "" : ", ") << quoted(stage_name(static_cast<Stage>(s))) << ": " << number(r.device_ms[s]);
    first = false;
  }
  out << "}}";
}

}  // namespace

void write_report(const std::string& path, const RunInfo& info, const std::vector<ScanRecord>& records) {
  const Summary s = summarize(records);
  write_atomically(path, [&](std::ostream& out) {
    const Params& p = info.params;
    out << "{\n  \"input\": " << quoted(info.input) << ",\n  \"backend\": " << quoted(info.backend)
        << ",\n  \"device\": " << quoted(info.device) << ",\n  \"frame\": " << quoted(info.frame)
        << ",\n  \"params\": {";
    for (const ParamField& f : param_fields())
      out << (&f == &param_fields().front() ? "" : ", ") << quoted(f.name) << ": "
          << (f.numeric ? f.get(p) : quoted(f.get(p)));
    out << "},\n  \"scans\": [\n";
    for (std::size_t i = 0; i < records.size(); ++i) {
      write_record(out, records[i]);
      out << (i + 1 < records.size() ? ",\n" : "\n");
    }
    out << "  ],\n  \"totals\": {\"scans\": " << records.size() << ", \"points_in\": " << s.points_in
        << ", \"map_size\": " << s.map_size << ", \"outcomes\": {";
    bool first = true;
    for (const auto& [o, n] : s.outcomes) {
      out << (first ? "" : ", ") << quoted(o) << ": " << n;
      first = false;
    }
    out << "}, \"drops\": {";
    for (std::size_t i = 0; i < s.drops.size(); ++i)
      out << (i ? ", " : "") << quoted(s.drops[i].first) << ": " << s.drops[i].second;
    out << "}},\n  \"latency\": {";
    first = true;
    for (const auto& [o, l] : s.latency) {
      out << (first ? "\n    " : ",\n    ") << quoted(o) << ": ";
      write_latency(out, l);
      first = false;
    }
    out << "\n  }\n}\n";
  });
}

}  // namespace esoc
