#include "app/map_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "app/outputs.hpp"
#include "app/progress.hpp"
#include "io/atomic_file.hpp"
#include "core/pipeline.hpp"
#include "io/output_set.hpp"
#include "io/pcd.hpp"
#include "io/poses.hpp"
#include "io/report.hpp"
#include "io/run_record.hpp"
#include "opencl/backend_factory.hpp"
#include "ros2/run_mcap.hpp"

namespace esoc::app {
namespace {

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

}  // namespace

std::string snapshot_name(const std::string& dir, std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "map_%06zu.pcd", index);
  return (std::filesystem::path(dir) / name).string();
}

MapRunResult run_mapping(const MapRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  MapRunResult result;
  result.params = resolve_params(o.settings);
  Params& params = result.params;
  // Registration alone maps without poses.
  const Input opened(o.input, params.registration.mode != Registration::Off, params.scan.raw_capacity);
  // Before any work: a run killed after its commit point is finished, every
  // output can be written, and none is an input.
  recover_outputs(o.out);
  const InputFiles inputs = [&](const auto& each) { opened.for_each_file(each); };
  check_outputs({{"out", o.out}, {"report", o.report}, {"trajectory", o.trajectory}, {"mcap", o.mcap}}, inputs);
  sweep_stale_temporaries(journal_path(o.out));
  if (!o.snapshot_dir.empty()) check_snapshot_dir(o.snapshot_dir, inputs);
  const std::unique_ptr<ScanSource> scans = opened.scans(o.max_scans);
  ScanSource& source = *scans;
  Scan scan;  // its memory reused from scan to scan
  bool more = source.next(scan);
  if (more && params.engine == Engine::Hash) {
    PlatformGuess guess;
    params = resolve_params(o.settings, &scan.xyz, &guess);
    result.guess = guess;
  }
  Pipeline pipeline = make_pipeline(o.backend, params, o.opencl);
  result.device = pipeline.engine().describe();
  const Frame frame = o.frame == "world" ? Frame::World : Frame::Lidar;

  // Every output streams to its temporary as the scans go, and all of them
  // appear at the end, together (io/output_set).
  OutputSet outputs(o.out);
  std::optional<ReportWriter> report_out;
  if (!o.report.empty())
    report_out.emplace(outputs.open(o.report), RunInfo{o.input.input, o.backend, result.device, o.frame, params});
  std::optional<PoseWriter> trajectory_out;
  if (!o.trajectory.empty())
    trajectory_out.emplace(outputs.open(o.trajectory), o.trajectory_format == "tum" ? PoseFormat::Tum : PoseFormat::Kitti);
  std::optional<ros2::McapRun> mcap_out;
  if (!o.mcap.empty()) mcap_out.emplace(outputs.open(o.mcap), result.device);
  std::set<std::string> snapshots;

  SummaryBuilder totals;
  RunRecord record;
  Progress progress("map", source.size().value_or(0));
  std::size_t mapped = 0;
  double last_stamp = 0;
  for (; more; more = source.next(scan)) {
    ScanRecord r;
    try {
      r = pipeline.process(scan.index, scan.xyz, scan.pose,
                           scan.has_time ? scan.time : std::numeric_limits<double>::quiet_NaN(),
                           scan.point_times.empty() ? nullptr : &scan.point_times);
    } catch (const std::length_error& e) {
      throw std::runtime_error(scan.name + ": " + e.what());
    }
    totals.add(r);
    record.outcomes.add(r.outcome);
    if (report_out) report_out->add(r);
    if (trajectory_out) trajectory_out->add(scan.time, r.pose);  // the pose the pipeline ran the scan on
    // An MCAP is stamped at the scans' times; a folder's without them, at 10 Hz.
    const double stamp = std::max(0.0, scan.has_time ? scan.time : 0.1 * double(scan.index));
    if (mcap_out) mcap_out->add_scan(stamp, r);
    last_stamp = stamp;
    if (maps(r.outcome) && o.snapshot_every && ++mapped % o.snapshot_every == 0) {
      const std::string name = snapshot_name(o.snapshot_dir, scan.index);
      const std::vector<float> snapshot = pipeline.map(frame);
      outputs.write(name, [&](std::ostream& out) { write_pcd(out, snapshot); });
      snapshots.insert(name);
      if (mcap_out) mcap_out->add_map(stamp, frame == Frame::World ? snapshot : pipeline.map(Frame::World));
    }
    progress.update(scan.index + 1, std::string(outcome_name(r.outcome)) + ", map " + std::to_string(r.map_size));
  }
  progress.done();

  result.summary = totals.summary();
  const std::vector<float> map = pipeline.map(frame);
  if (map.empty()) {
    std::string why;
    for (const auto& [name, count] : result.summary.drops) why += " " + name + " " + std::to_string(count);
    for (const std::string& note : starving_notes(result.summary, params)) why += "; " + note;
    throw std::runtime_error("the map is empty: every point was dropped (" +
                             std::to_string(result.summary.points_in) + " points in; drops:" + why +
                             "); nothing written");
  }
  opened.record(record);
  record.frame = o.frame;
  record.params = record_params(params);
  if (!o.trajectory.empty() && o.trajectory != kStdout) {  // a file that evaluate and render can find
    record.trajectory = std::filesystem::absolute(o.trajectory).string();
    record.trajectory_format = o.trajectory_format;
  }
  if (report_out) report_out->finish(result.summary, source.skipped());
  outputs.write(o.out, [&](std::ostream& out) { write_pcd(out, map, record_comments(record)); });
  if (mcap_out) {
    mcap_out->add_map(last_stamp, frame == Frame::World ? map : pipeline.map(Frame::World));
    mcap_out->finish();
  }
  if (!o.snapshot_dir.empty())  // the previous run's snapshots go with its set
    for (const auto& old : previous_snapshots(o.snapshot_dir))
      if (!snapshots.count(old)) outputs.remove_at_commit(old);
  outputs.commit();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.source = source.describe();
  result.has_poses = opened.has_poses();
  return result;
}

}  // namespace esoc::app
