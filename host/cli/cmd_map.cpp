#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "args.hpp"
#include "commands.hpp"
#include "input_flags.hpp"
#include "input_source.hpp"
#include "atomic_file.hpp"
#include "output_set.hpp"
#include "output_paths.hpp"
#include "backend_factory.hpp"
#include "params_flags.hpp"
#include "pcd.hpp"
#include "pipeline.hpp"
#include "progress.hpp"
#include "registration.hpp"
#include "poses.hpp"
#include "report.hpp"
#include "run_record.hpp"
#include "sequence.hpp"
#include "summary.hpp"

namespace esoc::cli {
namespace {

BufferMode buffer_mode(const std::string& name) {
  if (name == "device") return BufferMode::Device;
  if (name == "zero-copy") return BufferMode::ZeroCopy;
  throw UsageError("--buffers: expected device or zero-copy, found '" + name + "'");
}

std::string snapshot_name(const std::string& dir, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "map_%06zu.pcd", index);
  return (std::filesystem::path(dir) / name).string();
}

// The snapshots in `dir` ("map_NNNNNN.pcd"), as snapshot_name spells them.
std::vector<std::string> previous_snapshots(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= 14 && name.rfind("map_", 0) == 0 && name.compare(name.size() - 4, 4, ".pcd") == 0 &&
        name.find_first_not_of("0123456789", 4) == name.size() - 4)
      out.push_back((std::filesystem::path(dir) / name).string());
  }
  return out;
}

// How many scans registration aligned and why the others kept their prior;
// a warning on stderr when, with no poses, that prior was a guess.
void print_registration(const RegistrationTotals& t, bool has_poses) {
  if (t.scans == 0) return;
  std::size_t kept = 0;
  std::string reasons;
  for (const auto& [reason, n] : t.fallbacks) {
    kept += n;
    reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(n);
  }
  std::printf("registration: %zu scans, %zu aligned, %zu kept the prior%s; %.1f iterations a scan, residual %.3f m",
              t.scans, t.scans - kept, kept, reasons.empty() ? "" : (" (" + reasons + ")").c_str(),
              static_cast<double>(t.iterations) / static_cast<double>(t.scans),
              t.residual_sum_m / static_cast<double>(t.scans));
  if (t.odometry_jumps > 0) std::printf(", odometry jumps %zu", t.odometry_jumps);
  if (t.other_starts > 0) std::printf(", from another start %zu", t.other_starts);
  std::printf("\n");
  const auto first = t.fallbacks.find(kEmptyMapFallback);
  const std::size_t guessed = kept - (first == t.fallbacks.end() ? 0 : first->second);
  if (has_poses || guessed == 0) return;
  std::fflush(stdout);  // the warning after the line it explains
  std::fprintf(stderr,
               "esoc-lam map: warning: %zu of %zu scans kept their prior, which with no poses is a "
               "constant-velocity guess: their poses were not measured, and the map may be wrong around them "
               "(the report's registration.fallback says which)\n",
               guessed, t.scans);
}

void print_summary(const Summary& s, const std::string& out, double wall_s, bool has_poses) {
  std::printf("scans: %zu in %.1f s (", s.scans(), wall_s);
  bool first = true;
  for (const auto& [o, n] : s.outcomes) {
    std::printf("%s%s %zu", first ? "" : ", ", o.c_str(), n);
    first = false;
  }
  std::printf(")\n");
  for (const auto& [o, l] : s.latency)
    std::printf("latency %-10s mean %.2f ms  p50 %.2f ms  p95 %.2f ms  max %.2f ms  (%zu scans)\n", o.c_str(), l.mean,
                l.p50, l.p95, l.max, l.count);
  std::printf("drops:");
  for (const auto& [name, n] : s.drops) std::printf(" %s %llu", name.c_str(), static_cast<unsigned long long>(n));
  std::printf("\n");
  print_registration(s.registration, has_poses);
  std::printf("map: %u points -> %s\n", s.map_size, out.c_str());
}

}  // namespace

int run_map(const std::vector<std::string>& tokens) {
  Args args(tokens, {"in-order", "onchip"});
  const std::string out = args.required("out");
  const std::string report = args.text("report", "");
  const std::string trajectory = args.text("trajectory", "");
  const std::string trajectory_format = args.text("trajectory-format", "kitti");
  if (trajectory_format != "kitti" && trajectory_format != "tum")
    throw UsageError("--trajectory-format: expected kitti or tum, found '" + trajectory_format + "'");
  const std::string backend_name = args.text("backend", "opencl");
  const std::string frame_name = args.text("frame", "world");
  if (frame_name != "world" && frame_name != "lidar")
    throw UsageError("--frame: expected world or lidar, found '" + frame_name + "'");
  if (backend_name != "opencl" && backend_name != "reference")
    throw UsageError("--backend: expected opencl or reference, found '" + backend_name + "'");
  OpenClOptions cl;
  cl.device = args.text("device", "");
  cl.in_order = args.enabled("in-order");
  cl.binary = args.text("binary", "");
  cl.onchip = args.enabled("onchip");
  cl.buffers = buffer_mode(args.text("buffers", "device"));
  InputFlags in = read_input_flags(args);
  const std::string& input = in.input;
  const std::uint64_t max_scans = args.count("max-scans", 0);
  const std::uint64_t snapshot_every = args.count("snapshot-every", 0);
  const std::string snapshot_dir = args.text("snapshot-dir", "");
  if ((snapshot_every > 0) != !snapshot_dir.empty())
    throw UsageError("--snapshot-every and --snapshot-dir go together");
  const Params params = read_params(args);
  args.finish();
  if (input.empty()) throw UsageError("--input or --bag is required");
  if (cl.onchip && params.engine == Engine::Hash)
    throw UsageError("--onchip builds the paper engine's FPGA variant; the hash engine has none");

  const auto t0 = std::chrono::steady_clock::now();
  const Input opened(in, params.registration != Registration::Off);  // registration alone maps without poses
  // Before any work: a run killed after its commit point is finished, every
  // output can be written, and none is an input.
  recover_outputs(out);
  const InputFiles inputs = [&](const auto& each) { opened.for_each_file(each); };
  check_outputs({{"out", out}, {"report", report}, {"trajectory", trajectory}}, inputs);
  sweep_stale_temporaries(journal_path(out));
  if (!snapshot_dir.empty()) check_snapshot_dir(snapshot_dir, inputs);
  Pipeline pipeline(params, make_engine(backend_name, params, cl));
  const std::string device = pipeline.engine().describe();
  const Frame frame = frame_name == "world" ? Frame::World : Frame::Lidar;

  // Every output streams to its temporary as the scans go, and all of them
  // appear at the end, together (io/output_set).
  OutputSet outputs(out);
  std::optional<ReportWriter> report_out;
  if (!report.empty()) report_out.emplace(outputs.open(report), RunInfo{input, backend_name, device, frame_name, params});
  std::optional<PoseWriter> trajectory_out;
  if (!trajectory.empty())
    trajectory_out.emplace(outputs.open(trajectory), trajectory_format == "tum" ? PoseFormat::Tum : PoseFormat::Kitti);
  std::set<std::string> snapshots;

  const std::unique_ptr<ScanSource> scans = opened.scans(max_scans);
  ScanSource& source = *scans;
  SummaryBuilder totals;
  RunRecord record;
  Progress progress("map", source.size().value_or(0));
  Scan scan;  // its memory reused from scan to scan
  std::size_t mapped = 0;
  while (source.next(scan)) {
    ScanRecord r;
    try {
      r = pipeline.process(scan.index, scan.xyz, scan.pose);
    } catch (const std::length_error& e) {
      throw std::runtime_error(scan.name + ": " + e.what());
    }
    totals.add(r);
    record.outcomes.add(r.outcome);
    if (report_out) report_out->add(r);
    if (trajectory_out) trajectory_out->add(scan.time, r.pose);  // the pose the pipeline ran the scan on
    if (r.outcome != Outcome::Skipped && snapshot_every && ++mapped % snapshot_every == 0) {
      const std::string name = snapshot_name(snapshot_dir, scan.index);
      outputs.write(name, [&](std::ostream& o) { write_pcd(o, pipeline.map(frame)); });
      snapshots.insert(name);
    }
    progress.update(scan.index + 1, std::string(outcome_name(r.outcome)) + ", map " + std::to_string(r.map_size));
  }
  progress.done();

  const Summary summary = totals.summary();
  const std::vector<float> map = pipeline.map(frame);
  if (map.empty()) {
    std::string why;
    for (const auto& [name, count] : summary.drops) why += " " + name + " " + std::to_string(count);
    throw std::runtime_error("the map is empty: every point was dropped (" + std::to_string(summary.points_in) +
                             " points in; drops:" + why + "); nothing written");
  }
  opened.record(record);
  record.frame = frame_name;
  record.params = record_params(params);
  if (!trajectory.empty()) {
    record.trajectory = std::filesystem::absolute(trajectory).string();
    record.trajectory_format = trajectory_format;
  }
  if (report_out) report_out->finish(summary, source.skipped());
  outputs.write(out, [&](std::ostream& o) { write_pcd(o, map, record_comments(record)); });
  if (!snapshot_dir.empty())  // the previous run's snapshots go with its set
    for (const auto& old : previous_snapshots(snapshot_dir))
      if (!snapshots.count(old)) outputs.remove_at_commit(old);
  outputs.commit();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("input: %s (%s)\nbackend: %s\n", input.c_str(), source.describe().c_str(), device.c_str());
  print_summary(summary, out, wall, opened.has_poses());
  return 0;
}

}  // namespace esoc::cli
