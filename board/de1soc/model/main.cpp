// esoc-fpga-model: the DE1-SoC resource budget and cycle estimates.
//   esoc-fpga-model budget [--engine E] [capacity flags] [--voxel-units N] [--bsp-reserve F]
//     exits 1 when the configuration cannot fit the Cyclone V
//   esoc-fpga-model cycles --input SEQ | --bag FILE [map flags] [--voxel-units N]
//     maps SEQ with the reference backend and estimates the FPGA latency of
//     every processed scan at 50 MHz (the paper's clock) and 100/140 MHz,
//     for either engine (the hash engine's with registration when it is on)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "cli/args.hpp"
#include "cycles.hpp"
#include "app/input.hpp"
#include "core/hash_engine.hpp"
#include "cli/input_flags.hpp"
#include "core/param_table.hpp"
#include "core/paper_engine.hpp"
#include "core/reference_backend.hpp"
#include "cli/params_flags.hpp"
#include "core/pipeline.hpp"
#include "opencl/backend_factory.hpp"
#include "resources.hpp"
#include "io/sequence.hpp"
#include "core/summary.hpp"

namespace esoc::fpga {
namespace {

int run_budget(cli::Args& args) {
  DesignOptions o;
  o.voxel_units = static_cast<int>(args.count("voxel-units", 1));
  o.bsp_reserve = args.number("bsp-reserve", o.bsp_reserve);
  const Params p = cli::read_params(args);
  args.finish();
  if (o.voxel_units < 1 || o.voxel_units > 4) throw cli::UsageError("--voxel-units: expected 1 to 4");
  if (o.bsp_reserve < 0 || o.bsp_reserve >= 1) throw cli::UsageError("--bsp-reserve: expected a share in [0, 1)");
  const Budget b = p.engine == Engine::Hash ? hash_budget(o.bsp_reserve) : budget(p, o);
  if (p.engine == Engine::Hash) {
    std::printf("the hash engine's program: its tables in DDR, no on-chip memory beyond registers\n");
  } else {
    std::printf("on-chip memories of the FPGA variant (capacities %u/%u/%u/%u):\n", p.scan.input_capacity,
                p.paper.quadrant_capacity, p.paper.voxel_capacity, p.scan.map_capacity);
    for (const auto& m : b.memories)
      std::printf("  %-40s %6ld x %3ld bit x%d  %9ld bits  %4ld M10K\n", m.name.c_str(), m.depth, m.width, m.copies,
                  m.bits(), m.blocks());
    std::printf("memory: %ld bits (%.1f %% of %ld), %ld M10K of %ld (%ld after a %.0f %% BSP reserve)\n",
                b.memory_bits(), 100.0 * b.memory_bits() / kMemoryBits, kMemoryBits, b.memory_blocks(), kM10kBlocks,
                b.blocks_available(), 100 * b.bsp_reserve);
  }
  std::printf("DSP blocks (one per FP32 multiplier):\n");
  for (const auto& u : b.dsp_uses) std::printf("  %4ld  %s\n", u.dsps, u.name.c_str());
  std::printf("DSP: %ld of %ld\n", b.dsps(), kDspBlocks);
  std::printf("paper, Table 1: %.0f %% memory bits, %ld DSP, %.0f %% ALMs (%ld ALMs: not modelled here)\n",
              100 * kPaperMemoryShare, kPaperDsps, 100 * kPaperAlmShare, kAlms);
  const auto problems = b.problems();
  for (const auto& why : problems) std::printf("DOES NOT FIT: %s\n", why.c_str());
  if (problems.empty()) std::printf("fits\n");
  return problems.empty() ? 0 : 1;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(p * v.size())) - 1];
}

void print_cycles(const std::map<std::string, std::vector<double>>& cycles) {
  for (const auto& [outcome, v] : cycles) {
    double mean = 0;
    for (double c : v) mean += c;
    mean /= v.size();
    const double p95 = percentile(v, 0.95);
    std::printf("  %-10s %4zu scans  mean %9.0f cycles, p95 %9.0f:", outcome.c_str(), v.size(), mean, p95);
    for (double mhz : {50.0, 100.0, 140.0})
      std::printf("  %5.1f / %5.1f ms @ %.0f MHz", mean / (mhz * 1e3), p95 / (mhz * 1e3), mhz);
    std::printf("\n");
  }
}

int paper_cycles(const app::Input& seq, const std::string& input, const Params& p, const CycleAssumptions& a) {
  auto backend = std::make_unique<ReferencePaperBackend>(p);
  ReferencePaperBackend& ref = *backend;
  Pipeline pipeline(p, std::make_unique<PaperEngine>(p, std::move(backend)));
  std::map<std::string, std::vector<double>> cycles;
  std::uint32_t map_before = 0;
  const auto source = seq.scans();
  for (Scan scan; source->next(scan);) {
    const ScanRecord r = pipeline.process(scan.index, scan.xyz, *scan.pose);
    if (r.outcome != Outcome::Skipped)
      cycles[outcome_name(r.outcome)].push_back(scan_cycles(r.outcome, r.counters, ref.last_trips(), map_before, a).total);
    map_before = r.map_size;
  }
  std::printf("estimated FPGA latency per scan, %s (range %.1f m, %d voxel pipeline%s; II %d, DDR fill %ld, "
              "on-chip fill %ld cycles)\n",
              input.c_str(), p.scan.max_range_m, a.voxel_units, a.voxel_units > 1 ? "s" : "", a.ii, a.ddr_fill,
              a.onchip_fill);
  print_cycles(cycles);
  std::printf("paper: 31 ms per scan at 50 MHz (about 32 fps). Device time only: host work, kernel launches and "
              "DDR contention are not modelled.\n");
  return 0;
}

int hash_cycles(const app::Input& seq, const std::string& input, const Params& p) {
  const HashAssumptions a;
  Pipeline pipeline = make_pipeline("reference", p);
  std::map<std::string, std::vector<double>> cycles;
  HashStageCycles sums;
  std::uint32_t map_before = 0;
  const auto source = seq.scans();
  for (Scan scan; source->next(scan);) {
    const ScanRecord r = pipeline.process(scan.index, scan.xyz, scan.pose);
    HashWork w;
    w.outcome = r.outcome;
    w.counters = r.counters;
    w.map_before = map_before;
    w.map_slots = p.hash_map_slots();
    w.scan_slots = esoc_scan_mask(r.counters[ESOC_C_POINTS_IN], p.scan.input_capacity, p.hash_scan_slots() - 1) + 1;
    w.iterations = r.registration.iterations;
    w.registration_points = r.registration.points;
    const HashStageCycles s = hash_scan_cycles(w, a);
    if (s.total > 0) {
      cycles[outcome_name(r.outcome)].push_back(s.total);
      sums.points += s.points, sums.scan += s.scan, sums.merge += s.merge, sums.refit += s.refit;
      sums.rows += s.rows, sums.sum += s.sum, sums.total += s.total;
    }
    map_before = r.map_size;
  }
  std::printf("estimated FPGA latency per scan, hash engine, %s (range %.1f m, registration %s; random DDR read "
              "%ld cycles, one per %.0f cycles, %.0f bytes per cycle streamed)\n",
              input.c_str(), p.scan.max_range_m, find_param("registration")->get(p).c_str(), a.random_latency, a.random_interval,
              a.stream_bytes_per_cycle);
  print_cycles(cycles);
  if (sums.total > 0)
    std::printf("  share of the cycles: hash_points %.0f %%, hash_scan %.0f %%, hash_merge %.0f %%, hash_refit %.0f %%, "
                "register_rows %.0f %%, register_sum %.0f %%\n",
                100 * sums.points / sums.total, 100 * sums.scan / sums.total, 100 * sums.merge / sums.total,
                100 * sums.refit / sums.total, 100 * sums.rows / sums.total, 100 * sums.sum / sums.total);
  std::printf("Device time only: host work (the registration solves on the ARM), kernel launches (two per "
              "iteration) and DDR contention with the ARM are not modelled.\n");
  return 0;
}

int run_cycles(cli::Args& args) {
  const app::InputSpec in = cli::read_input_flags(args);
  const std::string& input = in.input;
  CycleAssumptions a;
  a.voxel_units = static_cast<int>(args.count("voxel-units", 1));
  const Params p = cli::read_params(args);
  args.finish();
  if (input.empty()) throw cli::UsageError("--input or --bag is required");
  if (a.voxel_units < 1 || a.voxel_units > 4) throw cli::UsageError("--voxel-units: expected 1 to 4");
  const app::Input seq(in, p.registration.mode != Registration::Off);
  return p.engine == Engine::Hash ? hash_cycles(seq, input, p) : paper_cycles(seq, input, p, a);
}
}  // namespace
}  // namespace esoc::fpga

int main(int argc, char** argv) {
  using namespace esoc;
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    cli::Args args(std::vector<std::string>(argv + std::min(argc, 2), argv + argc), {});
    if (command == "budget") return fpga::run_budget(args);
    if (command == "cycles") return fpga::run_cycles(args);
    std::fprintf(stderr, "usage: esoc-fpga-model budget [--engine E] [capacity flags] [--voxel-units N] [--bsp-reserve F]\n"
                         "       esoc-fpga-model cycles --input SEQ | --bag FILE [map flags] [--voxel-units N]\n");
    return 2;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "esoc-fpga-model %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "esoc-fpga-model %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
