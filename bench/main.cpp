// esoc-bench: runs every benchmark (Google Benchmark flags apply) and, with
// --results FILE, writes the medians, the ratios against each peer from the
// same run, the targets and the machine as Markdown.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_file.hpp"
#include "esoc_bench.hpp"

namespace {

struct Result {
  double ms = 0;
  std::map<std::string, double> counters;
  std::string label;
};

// The console output, plus the medians (or the single runs) kept by name.
class Collector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const bool single = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
      if (!median && !single) continue;
      Result& out = results[r.run_name.str()];
      out.ms = r.GetAdjustedRealTime();
      out.label = r.report_label;
      for (const auto& [name, c] : r.counters) out.counters[name] = c.value;
    }
  }
  std::map<std::string, Result> results;
};

std::string first_line_with(const std::string& path, const std::string& key) {
  // Read as a stream: /proc files change size while read_file reads them.
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      std::string v = line.substr(line.find_first_of(":=") + 1);
      v.erase(0, v.find_first_not_of(" \t\""));
      v.erase(v.find_last_not_of(" \t\"") + 1);
      return v;
    }
  return "?";
}

std::string fmt(double v, const char* f = "%.3f") {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

const Result* find(const std::map<std::string, Result>& r, const std::string& name) {
  const auto it = r.find(name);
  return it == r.end() ? nullptr : &it->second;
}

double counter(const Result& r, const std::string& name) {
  const auto it = r.counters.find(name);
  return it == r.counters.end() ? 0 : it->second;
}

// The machine's core-to-core round trip, when measured: PoCL's times follow
// it (machine_bench.cpp).
std::string core_to_core(const std::map<std::string, Result>& r) {
  for (const auto& [name, res] : r)
    if (name.rfind("machine/core_to_core", 0) == 0)
      return " A cache line's round trip between CPUs 0 and 1 (`machine/core_to_core`): " + fmt(res.ms, "%.0f") +
             " ns; PoCL's times follow it, the reference's (one core) do not.";
  return "";
}

// The registration table, its targets, and the ratios against the peers.
void write_registration(std::ostringstream& md, const std::map<std::string, Result>& r) {
  md << "\n## Scan-to-map registration against its peers\n\n"
        "The simulated loop (2 cm range noise, 5 m): a local map of every 10th scan at its true pose, 59 "
        "query scans between them, each from a prior off its true pose by a seeded error (sigma 3 cm in x, y, "
        "1 cm in z, 1.5 deg yaw, 0.3 deg roll and pitch). Every method registers the same points (esoc-lam's "
        "registration points, at most 2048 of the scan) to the same map (the hash engine's points) from the "
        "same priors; a peer's target (search tree, covariances, normals) is set up once outside the timing, "
        "correspondences up to 0.2 m, at most 30 iterations (esoc-lam: 10). Errors against the true poses over "
        "every query; `registration/prior` is where every method starts. `"
     << esoc::bench::kLowDegeneracyName + 1
     << "`: esoc-lam with `--registration-degeneracy " << fmt(esoc::bench::kLowDegeneracy, "%g")
     << "`, the bound on weakly seen directions `--odometry-drift 6dof` takes (priors off in all six directions, as "
        "these are; the default suits a ground robot's).\n\n"
     << "| method | ms per scan | translation error p50 / p95 (mm) | rotation error p50 / p95 (deg) |\n"
        "|---|---|---|---|\n";
  for (const auto& [name, res] : r)
    if (name.rfind("registration/", 0) == 0)
      md << "| " << name << " | " << (name.rfind("registration/prior", 0) == 0 ? "-" : fmt(res.ms)) << " | "
         << fmt(counter(res, "t_err_mm_p50"), "%.1f") << " / " << fmt(counter(res, "t_err_mm_p95"), "%.1f") << " | "
         << fmt(counter(res, "r_err_deg_p50")) << " / " << fmt(counter(res, "r_err_deg_p95")) << " |\n";
  md << "\nA whole registered scan (registration, then the hash engine at the registered pose, the query "
        "merged into the map):\n\n| benchmark | ms per scan | stages (device ms) |\n|---|---|---|\n";
  for (const auto& [name, res] : r) {
    if (name.rfind("registered_scan/", 0) != 0) continue;
    std::string stages;
    for (const auto& [c, v] : res.counters)
      if (c != "map_points") stages += (stages.empty() ? "" : ", ") + c + " " + fmt(v);
    md << "| " << name << " | " << fmt(res.ms) << " | " << stages << " |\n";
  }

  const Result* esoc = find(r, "registration/esoc/reference");
  const Result* fastest = nullptr;
  std::string fastest_name;
  md << "\n| peer | peer ms / esoc-lam reference ms | esoc-lam's error no worse (p50 translation and rotation) |\n"
        "|---|---|---|\n";
  // esoc-lam's median errors, translation and rotation, no worse than the peer's.
  auto no_worse_than = [&](const Result& mine, const Result& peer) {
    return counter(mine, "t_err_mm_p50") <= counter(peer, "t_err_mm_p50") &&
           counter(mine, "r_err_deg_p50") <= counter(peer, "r_err_deg_p50");
  };
  for (const auto& [name, res] : r) {
    if (name.rfind("registration/peer/", 0) != 0 || !esoc) continue;
    md << "| " << name << " | " << fmt(res.ms / esoc->ms, "%.1fx") << " | " << (no_worse_than(*esoc, res) ? "yes" : "**no**")
       << " |\n";
    if (!fastest || res.ms < fastest->ms) {
      fastest = &res;
      fastest_name = name;
    }
  }
  md << "\nRegistration targets (28.8k-point scan, 5 m):\n\n";
  for (const auto& [backend, limit] : {std::pair<std::string, double>{"reference", 2.0}, {"opencl", 5.0}}) {
    const Result* whole = find(r, "registered_scan/hash/" + backend);
    if (whole)
      md << "- " << (whole->ms <= limit ? "met" : "**missed**") << ": registration plus the hash engine on "
         << backend << " <= " << fmt(limit, "%.0f") << " ms per scan (measured " << fmt(whole->ms) << " ms)\n";
  }
  const std::string low = std::string("registration/esoc/reference") + esoc::bench::kLowDegeneracyName;
  for (const std::string& name : {std::string("registration/esoc/reference"), low}) {
    const Result* mine = find(r, name);
    if (!mine || !fastest) continue;
    const bool no_worse = no_worse_than(*mine, *fastest);
    const bool met = no_worse && fastest->ms >= 5 * mine->ms;
    md << "- " << (met ? "met" : "**missed**") << ": >= 5x faster than the fastest peer (" << fastest_name
       << ") at equal or better error, " << name << " (measured " << fmt(fastest->ms / mine->ms, "%.1fx")
       << ", error " << (no_worse ? "no worse" : "worse") << ")\n";
  }
}

// Scans alone on the simulated street, against the bar KISS-ICP sets on the
// real street recordings (the figures; neither is on this machine).
void write_street(std::ostringstream& md, const std::map<std::string, Result>& r) {
  // Google Benchmark names these runs NAME/iterations:1/manual_time.
  auto base = [](const std::string& name) { return name.substr(0, name.find("/iterations:")); };
  const Result* ref = nullptr;
  for (const auto& [name, res] : r)
    if (base(name) == "scans_alone/street/reference") ref = &res;
  if (!ref) return;
  md << "\n## A car from its scans alone (simulated street)\n\n"
        "The simulated street (`esoc-lam simulate --scene street --seed 1 --realistic`: a 64-beam LiDAR, 128,000 "
        "rays, 2 cm range noise) driven "
     << fmt(counter(*ref, "path_m"), "%.1f")
     << " m at 4-10 m/s, mapped from its scans alone at 30 m (`--floor -100`, 0.3 m voxels); the time is the mean per scan "
        "over the whole drive, its first scans included (one drive a repetition). `street_elevation_corrected` is "
        "the same drive seen by a LiDAR whose beams fire 0.205 degrees above the elevations it reports (KITTI's "
        "HDL-64E), mapped with `--elevation-correction 0.205`.\n\n"
        "| benchmark | ms per scan | ATE aligned (m) | relative error per 10 m |\n|---|---|---|---|\n";
  for (const auto& [name, res] : r)
    if (name.rfind("scans_alone/", 0) == 0)
      md << "| " << base(name) << " | " << fmt(res.ms) << " | " << fmt(counter(res, "ate_aligned_m")) << " | "
         << fmt(counter(res, "rpe_10m_pct"), "%.2f %%") << " |\n";
  const bool accurate = counter(*ref, "ate_aligned_m") <= 0.12 && counter(*ref, "rpe_10m_pct") <= 0.6;
  md << "\nThe bar, KISS-ICP on the real street recordings on such a machine: 0.12 m ATE aligned over 83 m, 0.6 % "
        "per 10 m, about 58 ms per scan single-threaded; to be at least as accurate and ten times faster:\n\n"
     << "- " << (accurate && ref->ms <= 5.8 ? "met on the simulated street" : "**missed** on the simulated street")
     << ", reference (measured " << fmt(ref->ms) << " ms per scan, " << fmt(counter(*ref, "ate_aligned_m"))
     << " m ATE); **not run** on the recordings\n";
}

void write_results(const std::string& path, const std::map<std::string, Result>& r, const std::string& command) {
  std::ostringstream md;
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::string os = first_line_with("/etc/os-release", "PRETTY_NAME");
  md << "# esoc-lam benchmark results\n\nMade by `" << command << "` on " << date
     << ". Medians of the repetitions of one run; every ratio compares numbers from this same run.\n\n"
     << "Machine: " << first_line_with("/proc/cpuinfo", "model name") << ", " << std::thread::hardware_concurrency()
     << " cores, " << first_line_with("/proc/meminfo", "MemTotal") << " of memory, " << os << ", g++ " << __VERSION__
     << ". OpenCL: " << (find(r, "pipeline/hash/opencl/sim_5m") ? find(r, "pipeline/hash/opencl/sim_5m")->label : "?")
     << "." << core_to_core(r) << "\n\nTimes are host wall time per scan: upload, every stage, and the counter read-back (kernel "
        "launches and transfers included). Stage columns: device time from the OpenCL profiling events "
        "(PoCL) or the stage's wall time (reference), in ms.\n\n";

  md << "## Whole pipeline per scan\n\nSimulated RS-16 scans (28,800 rays) 0.125 m apart on the demo loop, "
        "and the 24 real BALM scans (tests/data, cropped to 5.1 m: 26.5-29.7k points); the hash engine's map prefilled to 16,384 points.\n\n"
     << "| benchmark | ms per scan | stages (device ms) | map points |\n|---|---|---|---|\n";
  for (const auto& [name, res] : r) {
    if (name.rfind("pipeline/", 0) != 0) continue;
    std::string stages;
    for (const auto& [c, v] : res.counters)
      if (c != "map_points") stages += (stages.empty() ? "" : ", ") + c + " " + fmt(v);
    md << "| " << name << " | " << fmt(res.ms) << " | " << stages << " | "
       << fmt(res.counters.count("map_points") ? res.counters.at("map_points") : 0, "%.0f") << " |\n";
  }

  md << "\n## Hash engine: points per scan\n\nPoints uniform in a flattened 5 m ball (z scaled by 0.3), "
     << esoc::bench::kPointsSweepScans
     << " scans 0.2 m apart, run once on an empty map a repetition: every voxel new, its planes fitted.\n\n"
     << "| points | reference ms | PoCL ms | reference ns/point |\n|---|---|---|---|\n";
  for (int n = 1 << 10; n <= 1 << 17; n <<= 1) {
    const std::string run = std::to_string(n) + "/iterations:" + std::to_string(esoc::bench::kPointsSweepScans);
    const Result* a = find(r, "points/hash/reference/" + run);
    const Result* b = find(r, "points/hash/opencl/" + run);
    if (!a || !b) continue;
    md << "| " << n << " | " << fmt(a->ms) << " | " << fmt(b->ms) << " | " << fmt(a->ms * 1e6 / n, "%.1f") << " |\n";
  }

  md << "\n## Hash engine: map size\n\nThe simulated scans at 5 m, the map prefilled to the size given.\n\n"
     << "| map points (prefill) | reference ms | PoCL ms |\n|---|---|---|\n";
  for (int m : {1 << 10, 1 << 14, 1 << 17, 1 << 20}) {
    const Result* a = find(r, "map/hash/reference/" + std::to_string(m));
    const Result* b = find(r, "map/hash/opencl/" + std::to_string(m));
    if (a && b) md << "| " << m << " | " << fmt(a->ms) << " | " << fmt(b->ms) << " |\n";
  }

  md << "\n## Peers on the same scans\n\n| benchmark | ms per scan |\n|---|---|\n";
  for (const auto& [name, res] : r)
    if (name.rfind("peer/", 0) == 0) md << "| " << name << " | " << fmt(res.ms) << " |\n";

  write_registration(md, r);
  write_street(md, r);

  const Result* hash_ref = find(r, "map/hash/reference/16384");
  const Result* hash_cl = find(r, "map/hash/opencl/16384");
  md << "\n## Ratios (peer time / esoc-lam time, same scans, same run)\n\n"
     << "esoc-lam here is the hash engine's whole pipeline on the reference backend, simulated scans at 5 m, "
        "map of 16,384+ points (`map/hash/reference/16384`).\n\n| peer | peer ms | ratio |\n|---|---|---|\n";
  for (const auto& [name, res] : r)
    if (name.rfind("peer/", 0) == 0 && name.find("/sim") != std::string::npos && hash_ref)
      md << "| " << name << " | " << fmt(res.ms) << " | " << fmt(res.ms / hash_ref->ms, "%.2fx") << " |\n";

  md << "\n## Targets\n\nThe hash engine's configuration for the targets (5 m, map of 16,384+ points) is measured "
        "twice in this run, by `pipeline/hash/<backend>/sim_5m` and by `map/hash/<backend>/16384`; both are shown, "
        "and their spread is this machine's noise.\n\n";
  auto target = [&](const std::string& what, bool ok, const std::string& measured) {
    md << "- " << (ok ? "met" : "**missed**") << ": " << what << " (measured " << measured << ")\n";
  };
  auto twice = [&](const std::string& what, const Result* a, const Result* b, double limit) {
    if (!a || !b) return;
    const int met = (a->ms <= limit) + (b->ms <= limit);
    md << "- " << (met == 2 ? "met" : met == 1 ? "**met in one of the two measurements**" : "**missed**") << ": " << what
       << " (measured " << fmt(a->ms) << " and " << fmt(b->ms) << " ms)\n";
  };
  const Result* voxelgrid = find(r, "peer/pcl_voxelgrid/sim");
  const Result* big = find(r, "map/hash/reference/1048576");
  const Result* big_cl = find(r, "map/hash/opencl/1048576");
  twice("hash engine on PoCL <= 1 ms per 28,800-point scan at 5 m, map >= 16k", find(r, "pipeline/hash/opencl/sim_5m"),
        hash_cl, 1.0);
  twice("hash engine on the reference <= 0.5 ms", find(r, "pipeline/hash/reference/sim_5m"), hash_ref, 0.5);
  if (hash_ref && voxelgrid)
    target("reference whole pipeline >= 3x faster than PCL VoxelGrid alone", voxelgrid->ms >= 3 * hash_ref->ms,
           fmt(voxelgrid->ms / hash_ref->ms, "%.2fx"));
  if (hash_ref && big) target("reference per-scan cost with a 1M-point map <= 1.5x the 16k one", big->ms <= 1.5 * hash_ref->ms,
                              fmt(big->ms / hash_ref->ms, "%.2fx"));
  if (hash_cl && big_cl) target("PoCL per-scan cost with a 1M-point map <= 1.5x the 16k one", big_cl->ms <= 1.5 * hash_cl->ms,
                                fmt(big_cl->ms / hash_cl->ms, "%.2fx"));
  for (const char* b : {"reference", "opencl"}) {
    const Result* paper = find(r, std::string("pipeline/paper/") + b + "/sim_2m");
    if (paper)
      md << "- the paper engine (" << b << ", 2 m, the paper's range) takes " << fmt(paper->ms)
         << " ms per scan here, against the paper's 31 ms on the DE1-SoC at 50 MHz (" << fmt(31.0 / paper->ms, "%.1fx")
         << " faster on this machine's CPU)\n";
  }
  esoc::write_atomically(path, [&](std::ostream& o) { o << md.str(); });
}

}  // namespace

int main(int argc, char** argv) {
  std::string results, command = "esoc-bench";
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--results") == 0 && i + 1 < argc) {
      results = argv[++i];
      continue;
    }
    if (i > 0) command += std::string(" ") + argv[i];
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
  esoc::bench::register_pipeline_benchmarks();
  esoc::bench::register_peer_benchmarks();
  esoc::bench::register_registration_benchmarks();
  esoc::bench::register_street_benchmarks();
  esoc::bench::register_machine_benchmarks();
  Collector collector;
  try {
    benchmark::RunSpecifiedBenchmarks(&collector);
    if (!results.empty()) write_results(results, collector.results, command);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "esoc-bench: error: %s\n", e.what());
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
