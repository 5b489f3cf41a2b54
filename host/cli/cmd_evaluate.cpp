#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli/args.hpp"
#include "eval/camera_truth.hpp"
#include "io/atomic_file.hpp"
#include "cli/commands.hpp"
#include "eval/evaluate.hpp"
#include "cli/input_flags.hpp"
#include "app/input.hpp"
#include "app/outputs.hpp"
#include "io/pose_pairing.hpp"
#include "cli/params_flags.hpp"
#include "core/map_engine.hpp"
#include "io/poses.hpp"
#include "io/sequence.hpp"
#include "eval/trajectory_error.hpp"
#include "io/world_file.hpp"

namespace esoc::cli {
namespace fs = std::filesystem;
namespace {

nlohmann::ordered_json json(const eval::CloudQuality& q) {
  return {{"points", q.points},
          {"error_share", q.error_share},
          {"mean_error_m", q.mean_error_m},
          {"coverage_share", q.coverage_share},
          {"bbox_min", {q.min.x(), q.min.y(), q.min.z()}},
          {"bbox_max", {q.max.x(), q.max.y(), q.max.z()}},
          {"mean_spacing_m", q.mean_spacing_m}};
}

void print(const char* what, const eval::CloudQuality& q) {
  std::printf("%-9s %7zu points  error %6.2f %%  mean error %.3f m  coverage %6.2f %%  spacing %.3f m  "
              "bbox [%.2f %.2f %.2f]..[%.2f %.2f %.2f]\n",
              what, q.points, 100 * q.error_share, q.mean_error_m, 100 * q.coverage_share, q.mean_spacing_m, q.min.x(),
              q.min.y(), q.min.z(), q.max.x(), q.max.y(), q.max.z());
}

nlohmann::ordered_json json(const eval::TrajectoryError& t) {
  nlohmann::ordered_json relative = nlohmann::ordered_json::array();
  for (const auto& r : t.relative)
    relative.push_back({{"length_m", r.length_m},
                        {"pairs", r.pairs},
                        {"translation_pct", r.translation_pct},
                        {"rotation_deg_per_m", r.rotation_deg_per_m}});
  return {{"poses", t.poses},
          {"path_m", t.path_m},
          {"ate_aligned_m", t.ate_aligned_m},
          {"ate_first_m", t.ate_first_m},
          {"relative", relative}};
}

void print(const eval::TrajectoryError& t, const std::string& path) {
  std::printf("trajectory %s: %zu poses over %.1f m  ATE %.3f m aligned, %.3f m from the first pose", path.c_str(),
              t.poses, t.path_m, t.ate_aligned_m, t.ate_first_m);
  for (const auto& r : t.relative)
    if (r.pairs > 0)
      std::printf("  RPE/%g m %.2f %% %.3f deg/m", r.length_m, r.translation_pct, r.rotation_deg_per_m);
  std::printf("\n");
}

// The run's trajectory (one pose per scan run) against the truth, when the
// map recorded one.
std::optional<eval::TrajectoryError> score_trajectory(const RunRecord* record, const std::vector<Pose3>& truth) {
  if (!record || record->trajectory.empty()) return std::nullopt;
  const PoseFile file = read_poses(record->trajectory, parse_pose_format(record->trajectory_format));
  if (file.poses.size() != truth.size())
    throw std::runtime_error(record->trajectory + ": " + std::to_string(file.poses.size()) + " poses for the " +
                             std::to_string(truth.size()) + " scans of the run record");
  return eval::trajectory_error(poses_of(file), truth);
}

// The ground truth of every scan: a folder pairs the file like its poses; a
// bag's scans pair with its lines by index (KITTI) or by time (TUM).
std::vector<Pose3> truth_poses(const Input& opened, const InputSpec& in, const std::string& gt_path) {
  if (opened.sequence()) {
    SequenceOptions gso = in.sequence;
    gso.poses = gt_path, gso.format = PoseFormat::Auto;
    return Sequence::open(in.input, gso).poses();
  }
  const PoseIndex file = PoseIndex::open(gt_path, PoseFormat::Auto);
  std::vector<Pose3> truth;
  for (std::size_t i = 0; i < opened.size(); ++i) {
    const std::string scan = in.input + " scan " + std::to_string(i);
    truth.push_back(file.at(file.format() == PoseFormat::Tum
                                ? pose_by_time(file, opened.times()[i], in.sequence.time_tolerance_s, scan)
                                : pose_by_index(file, i, scan))
                        .pose);
  }
  return truth;
}

}  // namespace

// A trajectory alone against the truth, pose by pose (a peer's, or a run's
// without its map): --trajectory FILE --gt-poses FILE.
int evaluate_trajectory(const std::vector<std::string>& tokens) {
  Args args(tokens, {});
  const std::string path = args.required("trajectory"), gt_path = args.required("gt-poses");
  const std::string calib_path = args.text("gt-calib", ""), out = app::output_path("out", args.text("out", ""));
  args.finish();
  app::check_outputs({{"out", out}}, app::input_files({path, gt_path, calib_path}));
  const std::vector<Pose3> estimate = poses_of(read_poses(path));
  std::vector<Pose3> truth = poses_of(read_poses(gt_path));
  if (!calib_path.empty()) truth = eval::lidar_truth(truth, read_kitti_calibration(calib_path));
  if (truth.size() < estimate.size())
    throw std::runtime_error(gt_path + ": " + std::to_string(truth.size()) + " poses for the " +
                             std::to_string(estimate.size()) + " of " + path);
  truth.resize(estimate.size());  // a truth may go on past the scans run
  const eval::TrajectoryError t = eval::trajectory_error(estimate, truth);
  print(t, path);
  if (!out.empty()) {
    const nlohmann::ordered_json doc = {{"trajectory", json(t)}};
    write_atomically(out, [&](std::ostream& o) { o << doc.dump(2) << "\n"; });
  }
  return 0;
}

int run_evaluate(const std::vector<std::string>& given) {
  if (std::find(given.begin(), given.end(), "--trajectory") != given.end()) return evaluate_trajectory(given);
  const RecordedMap recorded = read_map_argument(given, "esoc-lam evaluate MAP.pcd [--input SEQ]");
  const std::string& map_path = recorded.path;
  const RunRecord* record = recorded.run();
  const std::vector<std::string> tokens = record ? with_recorded_params(given, *record) : given;
  Args args(tokens, {});
  const InputSpec in = read_input_flags(args, record);
  std::string world_path = args.text("world", "");
  std::string gt_path = args.text("gt-poses", "");
  const std::string calib_path = args.text("gt-calib", "");
  const std::string out = app::output_path("out", args.text("out", ""));
  const std::string row = args.text("row", "");
  eval::QualityOptions qo;
  qo.error_threshold_m = args.number("error-threshold", qo.error_threshold_m);
  qo.coverage_radius_m = args.number("coverage-radius", qo.coverage_radius_m);
  const Params params = read_params(args);
  args.finish(1);
  if (in.input.empty()) throw UsageError("--input or --bag is required: the map has no run record naming its sequence");
  if (!calib_path.empty() && gt_path.empty()) throw UsageError("--gt-calib goes with --gt-poses");
  if (!(qo.error_threshold_m > 0) || !(qo.coverage_radius_m > 0))
    throw UsageError("--error-threshold and --coverage-radius must be positive");

  const std::string& input = in.input;
  const fs::path folder = in.bag ? fs::path() : fs::path(input);  // a bag has no world.txt or gt_poses.txt beside it
  if (!in.bag && world_path.empty() && fs::exists(folder / "world.txt")) world_path = (folder / "world.txt").string();
  if (!in.bag && gt_path.empty() && fs::exists(folder / "gt_poses.txt")) gt_path = (folder / "gt_poses.txt").string();
  const std::vector<float>& map = recorded.xyz;
  if (map.empty()) throw std::runtime_error(map_path + ": the map is empty: there is nothing to evaluate");
  const Input opened(in, !gt_path.empty(), params.scan.raw_capacity);  // a map made by registration alone
  app::check_outputs({{"out", out}}, [&](const auto& each) {
    opened.for_each_file(each);
    app::input_files({map_path, world_path, gt_path, calib_path})(each);
  });
  std::vector<Pose3> truth = gt_path.empty() ? opened.poses() : truth_poses(opened, in, gt_path);
  if (!calib_path.empty()) truth = eval::lidar_truth(truth, read_kitti_calibration(calib_path));  // KITTI's is its camera's
  std::vector<Pose3> odometry = opened.has_poses() ? opened.poses() : truth;
  // The scans the map was made from: the record's (a run with --max-scans
  // made fewer), unless a gate flag asks what another gate would have mapped.
  std::size_t scans = opened.size();
  std::vector<std::size_t> mapped;
  if (record && !gives_gate_flag(given)) {
    if (record->outcomes.size() > opened.size())
      throw std::runtime_error(map_path + ": its run record lists " + std::to_string(record->outcomes.size()) +
                               " scans, but " + input + " has " + std::to_string(opened.size()));
    scans = record->outcomes.size();
    mapped = mapped_indices(record->outcomes);
  } else {
    mapped = eval::mapped_scans(odometry, params);
  }
  odometry.resize(scans);
  truth.resize(scans);

  std::optional<sim::World> world;
  if (!world_path.empty()) world = read_world(world_path);
  const std::unique_ptr<ScanSource> source = opened.scans(scans);
  // A map made by registration alone is in the first scan's frame.
  const std::vector<float> placed = opened.has_poses() ? map : transform_points(map, truth.front());
  const eval::Evaluation e = eval::evaluate(placed, *source, odometry, truth, mapped, world, params, qo);
  const std::optional<eval::TrajectoryError> traj = gt_path.empty() ? std::nullopt : score_trajectory(record, truth);
  const eval::CloudQuality &mq = e.map, &bq = e.baseline;

  const std::string truth_name = world_path.empty() ? "reference cloud" : world_path;
  std::printf("map %s against %s (%s poses; observed surface %zu points within %.2f m of %zu mapped scans)\n",
              map_path.c_str(), truth_name.c_str(), gt_path.empty() ? "sequence" : "ground-truth", e.observed_points,
              params.scan.max_range_m, e.mapped_scans);
  print("map", mq);
  print("baseline", bq);
  if (traj) print(*traj, record->trajectory);
  if (!row.empty())
    std::printf("| %s | %.2f %% | %.1f %% | %zu | %.2f %% | %.1f %% | %zu |\n", row.c_str(), 100 * mq.error_share,
                100 * mq.coverage_share, mq.points, 100 * bq.error_share, 100 * bq.coverage_share, bq.points);
  if (!out.empty()) {
    nlohmann::ordered_json doc = {{"map", map_path},
                                        {"truth", truth_name},
                                        {"error_threshold_m", qo.error_threshold_m},
                                        {"coverage_radius_m", qo.coverage_radius_m},
                                        {"observed_points", e.observed_points},
                                        {"mapped_scans", e.mapped_scans},
                                        {"map_quality", json(mq)},
                                        {"baseline_quality", json(bq)}};
    if (traj) doc["trajectory"] = json(*traj);
    write_atomically(out, [&](std::ostream& o) { o << doc.dump(2) << "\n"; });
  }
  return 0;
}

}  // namespace esoc::cli
