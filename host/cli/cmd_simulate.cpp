#include <cstdio>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "args.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "kitti_bin.hpp"
#include "poses.hpp"
#include "progress.hpp"
#include "rs16.hpp"
#include "trajectory.hpp"

namespace esoc::cli {
namespace fs = std::filesystem;

namespace {

// A marker that lets a later simulate replace its own output, and nothing else.
constexpr const char* kMarker = ".esoc-lam-simulated";

}  // namespace

int run_simulate(const std::vector<std::string>& tokens) {
  Args args(tokens, {});
  const fs::path out = args.required("out");
  const std::uint64_t seed = args.count("seed", 1);
  sim::Rs16 sensor;
  sensor.range_noise_m = args.number("range-noise", 0.0);
  if (sensor.range_noise_m < 0) throw UsageError("--range-noise: expected a non-negative standard deviation");
  std::vector<Pose3> poses = sim::loop_around_table(sim::Drive{});
  const std::uint64_t scans = args.count("scans", poses.size());
  if (scans == 0) throw UsageError("--scans: expected at least 1");
  if (scans < poses.size()) poses.resize(scans);
  args.finish();

  if (fs::exists(out) && !fs::is_empty(out) && !fs::exists(out / kMarker))
    throw std::runtime_error(out.string() + ": exists and was not written by esoc-lam simulate; not replacing it");
  // Build the sequence beside the target, then swap it in whole.
  const fs::path tmp = out.string() + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp / "velodyne");
    const sim::World world = sim::furnished_room(seed);
    std::mt19937_64 rng(seed);
    Progress progress("simulate", poses.size());
    std::string times;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06zu.bin", i);
      write_kitti_bin((tmp / "velodyne" / name).string(), sim::scan(world, poses[i], sensor, rng), 0.0f);
      char t[32];
      std::snprintf(t, sizeof(t), "%.6f\n", static_cast<double>(i) / sim::Drive{}.scan_rate_hz);
      times += t;
      progress.update(i + 1, "");
    }
    progress.done();
    write_kitti_poses((tmp / "poses.txt").string(), poses);
    write_kitti_poses((tmp / "gt_poses.txt").string(), poses);
    write_atomically((tmp / "times.txt").string(), [&](std::ostream& o) { o << times; });
    write_atomically((tmp / kMarker).string(), [&](std::ostream& o) { o << "seed " << seed << "\n"; });
    fs::remove_all(out);
    fs::rename(tmp, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  std::printf("simulated %zu RS-16 scans (seed %llu, range noise %.3f m) into %s\n", poses.size(),
              static_cast<unsigned long long>(seed), sensor.range_noise_m, out.string().c_str());
  return 0;
}

}  // namespace esoc::cli
