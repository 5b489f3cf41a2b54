#include "io/report.hpp"

#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>

#include "core/param_table.hpp"
#include "core/summary.hpp"

namespace esoc {
namespace {

using Json = nlohmann::ordered_json;

// A finite number, or null (JSON has no NaN).
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json latency(const LatencyStats& s) {
  return {{"count", s.count}, {"mean_ms", number(s.mean)}, {"p50_ms", number(s.p50)},
          {"p95_ms", number(s.p95)}, {"max_ms", number(s.max)}};
}

Json per_quadrant(const Counters& c, int first) {
  return Json::array({c[first], c[first + 1], c[first + 2], c[first + 3]});
}

Json registration(const RegistrationResult& g) {
  return {{"iterations", g.iterations},
          {"correspondences", g.correspondences},
          {"held_directions", g.held},
          {"weighed_directions", g.weighed},
          {"residual_m", number(g.residual_m)},
          {"max_distance_m", number(g.max_distance_m)},
          {"correction_m", number(g.correction_m)},
          {"correction_deg", number(g.correction_deg)},
          {"fallback", g.fallback ? Json(g.fallback) : Json(nullptr)},
          {"unconverged", unconverged_name(g.convergence) ? Json(unconverged_name(g.convergence)) : Json(nullptr)},
          {"odometry_jump", g.odometry_jump},
          {"other_start", g.other_start}};
}

Json registration_totals(const RegistrationTotals& t) {
  Json fallbacks = Json::object();
  for (const auto& [reason, n] : t.fallbacks) fallbacks[reason] = n;
  Json unconverged = Json::object();
  for (const auto& [reason, n] : t.unconverged) unconverged[reason] = n;
  const double n = t.scans > 0 ? static_cast<double>(t.scans) : 1.0;
  return {{"scans", t.scans},
          {"iterations", t.iterations},
          {"correspondences", t.correspondences},
          {"correction_m", number(t.correction_m)},
          {"correction_deg", number(t.correction_deg)},
          {"mean_residual_m", number(t.residual_sum_m / n)},
          {"odometry_jumps", t.odometry_jumps},
          {"other_starts", t.other_starts},
          {"fallbacks", fallbacks},
          {"unconverged", unconverged}};
}

Json record(const ScanRecord& r) {
  const Counters& c = r.counters;
  Json drops = Json::object(), device = Json::object();
  for (const auto& [name, n] : drop_counts(c)) drops[name] = n;
  for (int s = 0; s < kStageCount; ++s)
    if (r.device_ms[s] >= 0) device[stage_name(static_cast<Stage>(s))] = number(r.device_ms[s]);
  Json out = {{"index", r.index},
          {"outcome", outcome_name(r.outcome)},
          {"points_in", r.points_in},
          {"kept", c[ESOC_C_KEPT]},
          {"drops", drops},
          {"quadrant_points", per_quadrant(c, ESOC_C_QUAD_COUNT)},
          {"quadrant_drops", per_quadrant(c, ESOC_C_QUAD_DROP)},
          {"voxels", per_quadrant(c, ESOC_C_VOXEL_COUNT)},
          {"voxel_drops", per_quadrant(c, ESOC_C_VOXEL_DROP)},
          {"scan_voxels", c[ESOC_C_SCAN_VOXELS]},
          {"map_matched", c[ESOC_C_MAP_MATCHED]},
          {"map_appended", c[ESOC_C_MAP_APPENDED]},
          {"map_size", r.map_size},
          {"deskew", deskewed_name(r.deskewed)},
          {"implausible_step", r.implausible_step},
          {"latency_ms", number(r.latency_ms)},
          {"device_ms", device}};
  if (r.registration.ran) out["registration"] = registration(r.registration);
  return out;
}

Json params(const Params& p) {
  Json out = Json::object();
  for (const ParamField& f : param_fields())
    out[f.name] = f.numeric ? Json::parse(f.get(p)) : Json(f.get(p));  // the table's exact text
  return out;
}

}  // namespace

ReportWriter::ReportWriter(std::ostream& out, const RunInfo& info) : out_(out), registration_(info.params.registration.mode != Registration::Off) {
  out_ << "{\n  \"input\": " << Json(info.input).dump() << ",\n  \"backend\": " << Json(info.backend).dump()
       << ",\n  \"device\": " << Json(info.device).dump() << ",\n  \"frame\": " << Json(info.frame).dump()
       << ",\n  \"params\": " << params(info.params).dump() << ",\n  \"scans\": [";
}

void ReportWriter::add(const ScanRecord& r) {
  // One scan a line, so that a long run's report stays readable and greppable.
  out_ << (scans_++ ? ",\n    " : "\n    ") << record(r).dump();
}

void ReportWriter::finish(const Summary& s, const std::vector<std::pair<std::string, std::size_t>>& skipped) {
  Json totals = {{"scans", s.scans()}, {"points_in", s.points_in}, {"map_size", s.map_size}};
  totals["skipped_inputs"] = Json::object();
  for (const auto& [why, n] : skipped) totals["skipped_inputs"][why] = n;
  for (const auto& [o, n] : s.outcomes) totals["outcomes"][o] = n;
  for (const auto& [name, n] : s.drops) totals["drops"][name] = n;
  totals["implausible_steps"] = s.implausible_steps;
  totals["deskewed"] = Json::object();
  for (const auto& [from, n] : s.deskewed) totals["deskewed"][from] = n;
  if (registration_) totals["registration"] = registration_totals(s.registration);
  Json latencies = Json::object();
  for (const auto& [o, l] : s.latency) latencies[o] = latency(l);
  out_ << "\n  ],\n  \"totals\": " << totals.dump() << ",\n  \"latency\": " << latencies.dump() << "\n}\n";
}

}  // namespace esoc
