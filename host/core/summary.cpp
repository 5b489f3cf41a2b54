#include "core/summary.hpp"

#include <cstdio>

#include "core/param_table.hpp"

namespace esoc {
namespace {

// The implausible steps a summary names; the rest are counted.
constexpr std::size_t kNamedScans = 10;

}  // namespace

std::vector<std::pair<std::string, std::uint64_t>> drop_counts(const Counters& c) {
  std::uint64_t quadrant = 0, voxel = 0;
  for (int q = 0; q < 4; ++q) {
    quadrant += c[ESOC_C_QUAD_DROP + q];
    voxel += c[ESOC_C_VOXEL_DROP + q];
  }
  return {{"blind_zone", c[ESOC_C_BLIND_ZONE]},   {"self_box", c[ESOC_C_SELF_BOX]},
          {"nonfinite", c[ESOC_C_NONFINITE]},     {"out_of_range", c[ESOC_C_OUT_OF_RANGE]},
          {"input_capacity", c[ESOC_C_INPUT_CAP]}, {"floor", c[ESOC_C_FLOOR]},
          {"quadrant_capacity", quadrant},         {"voxel_capacity", voxel},
          {"map_capacity", c[ESOC_C_MAP_DROP]},    {"key_range", c[ESOC_C_KEY_RANGE]},
          {"sparse_voxel", c[ESOC_C_SPARSE]}};
}

std::size_t Summary::scans() const {
  std::size_t n = 0;
  for (const auto& o : outcomes) n += o.second;
  return n;
}

SummaryBuilder::SummaryBuilder() { totals_.drops = drop_counts(Counters{}); }

void SummaryBuilder::add(const ScanRecord& r) {
  const std::string o = outcome_name(r.outcome);
  ++totals_.outcomes[o];
  totals_.points_in += r.points_in;
  if (maps(r.outcome)) latency_[o].add(r.latency_ms);
  if (r.outcome == Outcome::Init || r.outcome == Outcome::Integrated) totals_.points_scoped += r.counters[ESOC_C_POINTS_IN];
  const auto d = drop_counts(r.counters);
  for (std::size_t i = 0; i < d.size(); ++i) totals_.drops[i].second += d[i].second;
  totals_.map_size = r.map_size;
  if (r.deskewed != Deskewed::No) ++totals_.deskewed[deskewed_name(r.deskewed)];
  if (r.implausible_step && ++totals_.implausible_steps <= kNamedScans) totals_.implausible_scans.push_back(r.index);
  const RegistrationResult& g = r.registration;
  if (!g.ran) return;
  RegistrationTotals& t = totals_.registration;
  ++t.scans;
  t.iterations += g.iterations;
  t.correspondences += g.correspondences;
  t.correction_m += g.correction_m;
  t.correction_deg += g.correction_deg;
  t.residual_sum_m += g.residual_m;
  if (g.fallback) ++t.fallbacks[g.fallback];
  if (const char* why = unconverged_name(g.convergence)) ++t.unconverged[why];
  t.odometry_jumps += g.odometry_jump;
  t.other_starts += g.other_start;
}

std::vector<StarvingParam> starving_params(const Summary& s) {
  auto dropped = [&](const char* name) {
    for (const auto& [n, count] : s.drops)
      if (n == name) return count;
    return std::uint64_t{0};
  };
  std::vector<StarvingParam> out;
  const std::uint64_t finite = s.points_scoped - dropped("nonfinite"), far = dropped("out_of_range");
  if (finite > 0 && far * 10 > finite * 9) out.push_back({"range", far, finite});
  const std::uint64_t in_scope = finite - far, floor = dropped("floor");
  if (in_scope > 0 && floor * 2 > in_scope) out.push_back({"floor", floor, in_scope});
  return out;
}

std::vector<std::string> starving_notes(const Summary& summary, const Params& params) {
  std::vector<std::string> out;
  for (const StarvingParam& w : starving_params(summary)) {
    char share[32];
    std::snprintf(share, sizeof(share), "%.1f %%", 100.0 * static_cast<double>(w.dropped) / static_cast<double>(w.of));
    const std::string value = find_param(w.param)->get(params);
    if (w.param == "range")
      out.push_back("--range " + value + " dropped " + std::to_string(w.dropped) + " of the " + std::to_string(w.of) +
                    " finite points (" + share + "): the map holds only what lies within " + value +
                    " m of the sensor; a larger --range keeps more");
    else
      out.push_back("--floor " + value + " cut " + std::to_string(w.dropped) + " of the " + std::to_string(w.of) +
                    " points in scope (" + share + "): the ground, or more, lies below it in the LiDAR frame; a "
                    "lower --floor keeps it (-100: no cut)");
  }
  return out;
}

Summary SummaryBuilder::summary() const {
  Summary s = totals_;
  for (const auto& [o, h] : latency_) s.latency[o] = h.stats();
  return s;
}

Summary summarize(const std::vector<ScanRecord>& records) {
  SummaryBuilder b;
  for (const auto& r : records) b.add(r);
  return b.summary();
}

}  // namespace esoc
