#include <cstdio>
#include <optional>
#include <stdexcept>

#include "app/map_run.hpp"
#include "app/outputs.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "cli/params_flags.hpp"
#include "core/registration/result.hpp"
#include "core/summary.hpp"
#include "opencl/backend_factory.hpp"

namespace esoc::cli {
namespace {

BufferMode buffer_mode(const std::string& name) {
  if (name == "device") return BufferMode::Device;
  if (name == "zero-copy") return BufferMode::ZeroCopy;
  throw UsageError("--buffers: expected device or zero-copy, found '" + name + "'");
}

// How many scans registration aligned and why the others kept their prior;
// a warning on stderr when, with no poses, that prior was a guess.
void print_registration(std::FILE* to, const RegistrationTotals& t, bool has_poses) {
  if (t.scans == 0) return;
  std::size_t kept = 0;
  std::string reasons;
  for (const auto& [reason, n] : t.fallbacks) {
    kept += n;
    reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(n);
  }
  std::fprintf(to, "registration: %zu scans, %zu aligned, %zu kept the prior%s; %.1f iterations a scan, residual %.3f m",
              t.scans, t.scans - kept, kept, reasons.empty() ? "" : (" (" + reasons + ")").c_str(),
              static_cast<double>(t.iterations) / static_cast<double>(t.scans),
              t.residual_sum_m / static_cast<double>(t.scans));
  if (t.odometry_jumps > 0) std::fprintf(to, ", odometry jumps %zu", t.odometry_jumps);
  if (t.other_starts > 0) std::fprintf(to, ", from another start %zu", t.other_starts);
  std::size_t unconverged = 0;
  std::string why;
  for (const auto& [reason, n] : t.unconverged) {
    unconverged += n;
    why += (why.empty() ? "" : ", ") + reason + " " + std::to_string(n);
  }
  if (unconverged > 0) std::fprintf(to, "; %zu not mapped, unconverged (%s)", unconverged, why.c_str());
  std::fprintf(to, "\n");
  const auto first = t.fallbacks.find(kEmptyMapFallback);
  const std::size_t guessed = kept - (first == t.fallbacks.end() ? 0 : first->second);
  if (has_poses || guessed == 0) return;
  std::fflush(to);  // the warning after the line it explains
  std::fprintf(stderr,
               "esoc-lam map: warning: %zu of %zu scans kept their prior, which with no poses is a "
               "constant-velocity guess: their poses were not measured, and the map may be wrong around them "
               "(the report's registration.fallback says which)\n",
               guessed, t.scans);
}

// What the hash engine's defaults followed: the platform, given or guessed
// from the first scan, and the range and floor cut the run took.
void print_platform(std::FILE* to, const Params& p, const std::optional<PlatformGuess>& guess, bool given) {
  std::fprintf(to, "platform: %s", platform_name(p.hash.platform));
  if (given) std::fprintf(to, " (given)");
  else if (guess && guess->ground_found)
    std::fprintf(to, " (from the first scan: ground %.2f m below the sensor, tilted %.1f degrees)", guess->ground_height_m,
                guess->tilt_deg);
  else if (guess) std::fprintf(to, " (from the first scan: no ground found)");
  std::fprintf(to, "; range %s m, leaf %s m, ", find_param("range")->get(p).c_str(), find_param("leaf")->get(p).c_str());
  if (p.scan.floor_z_m <= -p.scan.max_range_m) std::fprintf(to, "no floor cut\n");
  else std::fprintf(to, "floor cut at %s m\n", find_param("floor")->get(p).c_str());
}

void print_summary(std::FILE* to, const Summary& s, const std::string& out, double wall_s, bool has_poses) {
  std::fprintf(to, "scans: %zu in %.1f s (", s.scans(), wall_s);
  bool first = true;
  for (const auto& [o, n] : s.outcomes) {
    std::fprintf(to, "%s%s %zu", first ? "" : ", ", o.c_str(), n);
    first = false;
  }
  std::fprintf(to, ")\n");
  for (const auto& [o, l] : s.latency)
    std::fprintf(to, "latency %-10s mean %.2f ms  p50 %.2f ms  p95 %.2f ms  max %.2f ms  (%zu scans)\n", o.c_str(), l.mean,
                l.p50, l.p95, l.max, l.count);
  std::fprintf(to, "drops:");
  for (const auto& [name, n] : s.drops) std::fprintf(to, " %s %llu", name.c_str(), static_cast<unsigned long long>(n));
  std::fprintf(to, "\n");
  if (!s.deskewed.empty()) {
    std::fprintf(to, "deskewed:");
    for (const auto& [from, n] : s.deskewed)
      std::fprintf(to, " %zu scans from %s", n, from == "times" ? "point times" : "azimuth order");
    std::fprintf(to, "\n");
  }
  print_registration(to, s.registration, has_poses);
  std::fprintf(to, "map: %u points -> %s\n", s.map_size, out.c_str());
}

}  // namespace

int run_map(const std::vector<std::string>& tokens) {
  Args args(tokens, {"in-order", "onchip"});
  app::MapRunOptions o;
  o.out = app::output_path("out", args.required("out"));
  o.report = app::output_path("report", args.text("report", ""), app::Stream::Allowed);
  o.trajectory = app::output_path("trajectory", args.text("trajectory", ""), app::Stream::Allowed);
  o.mcap = app::output_path("mcap", args.text("mcap", ""));
  o.trajectory_format = args.text("trajectory-format", "kitti");
  if (o.trajectory_format != "kitti" && o.trajectory_format != "tum")
    throw UsageError("--trajectory-format: expected kitti or tum, found '" + o.trajectory_format + "'");
  o.backend = args.text("backend", "opencl");
  o.frame = args.text("frame", "world");
  if (o.frame != "world" && o.frame != "lidar")
    throw UsageError("--frame: expected world or lidar, found '" + o.frame + "'");
  try {
    check_backend_name(o.backend, "--backend");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.opencl.device = args.text("device", "");
  o.opencl.in_order = args.enabled("in-order");
  o.opencl.binary = args.text("binary", "");
  o.opencl.onchip = args.enabled("onchip");
  o.opencl.buffers = buffer_mode(args.text("buffers", "device"));
  o.input = read_input_flags(args);
  o.max_scans = args.count("max-scans", 0);
  o.snapshot_every = args.count("snapshot-every", 0);
  o.snapshot_dir = args.text("snapshot-dir", "");
  if ((o.snapshot_every > 0) != !o.snapshot_dir.empty())
    throw UsageError("--snapshot-every and --snapshot-dir go together");
  const Params params = read_params(args, &o.settings);
  args.finish();
  if (o.input.input.empty()) throw UsageError("--input or --bag is required");
  if (o.opencl.onchip && params.engine == Engine::Hash)
    throw UsageError("--onchip builds the paper engine's FPGA variant; the hash engine has none");
  const app::MapRunResult r = app::run_mapping(o);
  // With an output on stdout, the summary goes to stderr: stdout is that output alone.
  std::FILE* to = o.report == kStdout || o.trajectory == kStdout ? stderr : stdout;
  std::fprintf(to, "input: %s (%s)\nbackend: %s\n", o.input.input.c_str(), r.source.c_str(), r.device.c_str());
  print_summary(to, r.summary, o.out, r.wall_s, r.has_poses);
  if (r.params.engine == Engine::Hash) print_platform(to, r.params, r.guess, params.hash.platform != Platform::Auto);
  std::vector<std::string> notes = starving_notes(r.summary, r.params);
  if (const std::size_t n = r.summary.implausible_steps) {
    std::string scans;
    for (const std::size_t i : r.summary.implausible_scans) scans += (scans.empty() ? "" : ", ") + std::to_string(i);
    char bound[160];
    std::snprintf(bound, sizeof(bound), "longer than %g m and faster than %g m/s",
                  r.params.registration.odometry_jump_m, r.params.registration.max_speed_mps);
    notes.push_back(std::to_string(n) + " odometry step" + (n == 1 ? "" : "s") + " " + bound + ", at scan" +
                    (n == 1 ? " " : "s ") + scans + (n > r.summary.implausible_scans.size() ? ", ..." : "") +
                    ": a fault in the poses or a reset? Without registration each scan is mapped at its pose as "
                    "given (the report's implausible_step names them all)");
  }
  if (!notes.empty()) std::fflush(to);  // the warnings after the summary they explain
  for (const std::string& note : notes) std::fprintf(stderr, "esoc-lam map: warning: %s\n", note.c_str());
  return 0;
}

}  // namespace esoc::cli
