// esoc-fpga-model: the DE1-SoC resource budget and cycle estimates.
//   esoc-fpga-model budget [capacity flags] [--voxel-units N] [--bsp-reserve F]
//     exits 1 when the configuration cannot fit the Cyclone V
//   esoc-fpga-model cycles --input SEQ [map flags] [--voxel-units N]
//     maps SEQ with the reference backend and estimates the FPGA latency of
//     every processed scan at 50 MHz (the paper's clock) and 100/140 MHz
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "args.hpp"
#include "cycles.hpp"
#include "folder_source.hpp"
#include "input_flags.hpp"
#include "paper_engine.hpp"
#include "reference_backend.hpp"
#include "params_flags.hpp"
#include "pipeline.hpp"
#include "resources.hpp"
#include "sequence.hpp"
#include "summary.hpp"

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
  const Budget b = budget(p, o);
  std::printf("on-chip memories of the FPGA variant (capacities %u/%u/%u/%u):\n", p.input_capacity,
              p.quadrant_capacity, p.voxel_capacity, p.map_capacity);
  for (const auto& m : b.memories)
    std::printf("  %-40s %6ld x %3ld bit x%d  %9ld bits  %4ld M10K\n", m.name.c_str(), m.depth, m.width, m.copies,
                m.bits(), m.blocks());
  std::printf("memory: %ld bits (%.1f %% of %ld), %ld M10K of %ld (%ld after a %.0f %% BSP reserve)\n",
              b.memory_bits(), 100.0 * b.memory_bits() / kMemoryBits, kMemoryBits, b.memory_blocks(), kM10kBlocks,
              b.blocks_available(), 100 * b.bsp_reserve);
  std::printf("DSP: %ld of %ld (one per FP32 multiplier)\n", b.dsps, kDspBlocks);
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

int run_cycles(cli::Args& args) {
  const cli::InputFlags in = cli::read_input_flags(args);
  const std::string& input = in.input;
  CycleAssumptions a;
  a.voxel_units = static_cast<int>(args.count("voxel-units", 1));
  const Params p = cli::read_params(args);
  args.finish();
  if (input.empty()) throw cli::UsageError("--input is required");
  if (a.voxel_units < 1 || a.voxel_units > 4) throw cli::UsageError("--voxel-units: expected 1 to 4");
  if (p.engine != Engine::Paper) throw cli::UsageError("the cycle model covers the paper engine's kernels only");
  const Sequence seq = Sequence::open(input, in.sequence);
  auto backend = std::make_unique<ReferencePaperBackend>(p);
  ReferencePaperBackend& ref = *backend;
  Pipeline pipeline(p, std::make_unique<PaperEngine>(p, std::move(backend)));
  std::map<std::string, std::vector<double>> cycles;
  std::vector<double> all;
  std::uint32_t map_before = 0;
  FolderSource source(seq);
  for (Scan scan; source.next(scan);) {
    const ScanRecord r = pipeline.process(scan.index, scan.xyz, *scan.pose);
    if (r.outcome != Outcome::Skipped) {
      const StageCycles s = scan_cycles(r.outcome, r.counters, ref.last_trips(), map_before, a);
      cycles[outcome_name(r.outcome)].push_back(s.total);
      if (r.outcome == Outcome::Integrated) all.push_back(s.total);
    }
    map_before = r.map_size;
  }
  std::printf("estimated FPGA latency per scan, %s (range %.1f m, %d voxel pipeline%s; II %d, DDR fill %ld, "
              "on-chip fill %ld cycles)\n",
              input.c_str(), p.max_range_m, a.voxel_units, a.voxel_units > 1 ? "s" : "", a.ii, a.ddr_fill,
              a.onchip_fill);
  for (const auto& [outcome, v] : cycles) {
    double mean = 0;
    for (double c : v) mean += c;
    mean /= v.size();
    const double p95 = percentile(v, 0.95);
    std::printf("  %-10s %4zu scans  mean %9.0f cycles, p95 %9.0f:", outcome.c_str(), v.size(), mean, p95);
    for (double mhz : {50.0, 100.0, 140.0}) std::printf("  %5.1f / %5.1f ms @ %.0f MHz", mean / (mhz * 1e3), p95 / (mhz * 1e3), mhz);
    std::printf("\n");
  }
  std::printf("paper: 31 ms per scan at 50 MHz (about 32 fps). Device time only: host work, kernel launches and "
              "DDR contention are not modelled.\n");
  return 0;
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
    std::fprintf(stderr, "usage: esoc-fpga-model budget [capacity flags] [--voxel-units N] [--bsp-reserve F]\n"
                         "       esoc-fpga-model cycles --input SEQ [map flags] [--voxel-units N]\n");
    return 2;
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "esoc-fpga-model %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "esoc-fpga-model %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
