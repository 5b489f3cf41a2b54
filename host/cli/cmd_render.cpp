#include <cstdio>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/input_flags.hpp"
#include "app/input.hpp"
#include "app/outputs.hpp"
#include "cli/params_flags.hpp"
#include "io/png.hpp"
#include "render/raster.hpp"
#include "eval/reference.hpp"
#include "io/poses.hpp"
#include "io/sequence.hpp"

namespace esoc::cli {

int run_render(const std::vector<std::string>& given) {
  const RecordedMap recorded = read_map_argument(given, "esoc-lam render MAP.pcd --out map.png");
  const std::string& map_path = recorded.path;
  const RunRecord* record = recorded.run();
  Args args(record ? with_recorded_params(given, *record) : given, {});
  const std::string out = app::output_path("out", args.required("out"));
  const InputSpec in = read_input_flags(args, record);
  const std::uint64_t circles = args.count("circles", 6);
  const std::uint64_t pixels = args.count("pixels", 900);
  const Params params = read_params(args);  // range and gate, to place the scope circles
  args.finish(1);
  if (pixels < 64 || pixels > 8192) throw UsageError("--pixels: expected 64 to 8192");
  app::check_outputs({{"out", out}}, app::input_files({map_path}));

  render::TopDown scene;
  scene.map = recorded.xyz;
  scene.max_pixels = static_cast<int>(pixels);
  scene.scope_radius_m = params.scan.max_range_m;
  if (!in.input.empty()) {
    // The run's own poses (registered, when it registered) if it wrote them.
    std::vector<Pose3> poses;
    if (record && !record->trajectory.empty() && !gives_gate_flag(given)) {
      poses = poses_of(read_poses(record->trajectory, parse_pose_format(record->trajectory_format)));
    } else {
      poses = Input(in, false).poses();
    }
    const bool recorded_gate = record && !gives_gate_flag(given) && record->outcomes.size() <= poses.size();
    if (recorded_gate) poses.resize(record->outcomes.size());
    for (const auto& pose : poses) scene.trajectory.emplace_back(pose.translation().head<2>());
    // The scope circle at evenly spaced mapped scans.
    const auto mapped = recorded_gate ? mapped_indices(record->outcomes) : eval::mapped_scans(poses, params);
    for (std::uint64_t c = 0; c < circles && !mapped.empty(); ++c) {
      const std::size_t at = mapped[c * (mapped.size() - 1) / std::max<std::uint64_t>(1, circles - 1)];
      scene.scope_centres.emplace_back(poses[at].translation().head<2>());
    }
  }
  if (scene.map.empty()) throw std::runtime_error(map_path + ": the map is empty: nothing to draw");
  const render::Image image = render::draw(scene);
  write_png(out, image);
  std::printf("%s: %dx%d pixels, %zu map points%s\n", out.c_str(), image.width, image.height, scene.map.size() / 3,
              in.input.empty() ? "" : ", with the trajectory and scope circles");
  return 0;
}

}  // namespace esoc::cli
