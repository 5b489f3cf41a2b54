#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <string>

#include <unistd.h>

#include "cli/args.hpp"
#include "io/interrupt.hpp"
#include "io/atomic_file.hpp"
#include "cli/commands.hpp"
#include "io/kitti_bin.hpp"
#include "sim/odometry.hpp"
#include "io/poses.hpp"
#include "app/progress.hpp"
#include "sim/lidar.hpp"
#include "sim/street.hpp"
#include "sim/trajectory.hpp"
#include "io/world_file.hpp"

namespace esoc::cli {
namespace fs = std::filesystem;

namespace {

// A marker that lets a later simulate replace its own output, and nothing else.
constexpr const char* kMarker = ".esoc-lam-simulated";

// The first file in a simulated folder `out` that a simulation did not
// write (a map or a report left there), or "": the folder is replaced whole.
std::string foreign_file(const fs::path& out) {
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return "";
  const std::set<std::string> own = {"poses.txt", "gt_poses.txt", "world.txt", "times.txt", kMarker, "velodyne"};
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (!own.count(name) || (name == "velodyne") != e.is_directory()) return e.path().string();
  }
  if (!fs::is_directory(out / "velodyne", ec)) return "";
  for (const auto& e : fs::directory_iterator(out / "velodyne")) {
    const std::string name = e.path().filename().string();
    const bool scan = name.size() == 10 && name.compare(6, 4, ".bin") == 0 &&
                      name.find_first_not_of("0123456789") == 6 && e.is_regular_file();
    if (!scan) return e.path().string();
  }
  return "";
}

}  // namespace

int run_simulate(const std::vector<std::string>& tokens) {
  Args args(tokens, {"realistic", "traffic", "body"});
  const fs::path out = args.required("out");
  const std::uint64_t seed = args.count("seed", 1);
  // --realistic: the RS-16 datasheet's +-2 cm range accuracy (as one sigma)
  // and TurtleBot-like odometry: 2 % wheel scale, 1 % gyro scale, gyro bias
  // walk 0.002 rad/s per sqrt(s). Each can be set on its own.
  const bool realistic = args.enabled("realistic");
  const std::string scene = args.text("scene", "room");
  if (scene != "room" && scene != "street") throw UsageError("--scene: expected room or street, not '" + scene + "'");
  const bool street = scene == "street";
  const bool traffic = args.enabled("traffic");
  if (traffic && !street) throw UsageError("--traffic: only for --scene street");
  const bool body = args.enabled("body");
  if (body && !street) throw UsageError("--body: only for --scene street");
  sim::Lidar sensor = street ? sim::sixty_four_beams() : sim::Lidar{};
  sensor.range_noise_m = args.number("range-noise", realistic ? 0.02 : 0.0);
  sensor.elevation_error_deg = args.number("elevation-error", 0.0);
  if (body) sensor.body = sim::car_body();
  sim::OdometryErrors odo;
  odo.wheel_scale = args.number("wheel-scale", realistic ? 0.02 : 0.0);
  odo.gyro_scale = args.number("gyro-scale", realistic ? 0.01 : 0.0);
  odo.gyro_walk = args.number("gyro-walk", realistic ? 0.002 : 0.0);
  sim::Drive drive;
  drive.mount_pitch_deg = args.number("tilt", 0.0);
  drive.turn_rate_radps = args.number("turn-rate", drive.turn_rate_radps);
  drive.spin_deg = args.number("spin", 0.0);
  const double sweep_s = args.number("sweep-time", 1.0 / drive.scan_rate_hz);
  if (sensor.range_noise_m < 0) throw UsageError("--range-noise: expected a non-negative standard deviation");
  if (odo.gyro_walk < 0) throw UsageError("--gyro-walk: expected a non-negative density");
  if (std::fabs(drive.mount_pitch_deg) > 60) throw UsageError("--tilt: expected at most 60 degrees");
  if (std::fabs(sensor.elevation_error_deg) > 10) throw UsageError("--elevation-error: expected at most 10 degrees");
  if (street && drive.mount_pitch_deg != 0) throw UsageError("--tilt: only for --scene room");
  if (!(drive.turn_rate_radps > 0 && drive.turn_rate_radps <= 10))
    throw UsageError("--turn-rate: expected a rate in (0, 10] rad/s");
  if (!(sweep_s >= 0 && sweep_s <= 1.0 / drive.scan_rate_hz))
    throw UsageError("--sweep-time: expected 0 to the scan period (0.1 s)");
  if (!(drive.spin_deg >= 0 && drive.spin_deg <= 3600)) throw UsageError("--spin: expected 0 to 3600 degrees");
  if (street && (args.has("turn-rate") || drive.spin_deg != 0)) throw UsageError("--turn-rate, --spin: only for --scene room");
  std::vector<Pose3> poses = street ? sim::drive_down_street() : sim::loop_around_table(drive);
  const std::uint64_t scans = args.count("scans", poses.size());
  if (scans == 0) throw UsageError("--scans: expected at least 1");
  if (scans < poses.size()) poses.resize(scans);
  args.finish();
  odo.scan_period_s = 1.0 / drive.scan_rate_hz;
  const std::vector<Pose3> odometry = sim::dead_reckon(poses, odo, seed);

  if (fs::exists(out) && !fs::is_empty(out) && !fs::exists(out / kMarker))
    throw std::runtime_error(out.string() + ": exists and was not written by esoc-lam simulate; not replacing it");
  if (const std::string other = foreign_file(out); !other.empty())
    throw std::runtime_error(other + ": not a file esoc-lam simulate writes; not replacing the folder " + out.string() +
                             " that holds it (move it, or simulate into another folder)");
  // Build the sequence beside the target, then swap it in whole.
  const fs::path tmp = out.string() + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp / "velodyne");
    const sim::World world = street ? sim::street(seed) : sim::furnished_room(seed);
    std::mt19937_64 rng(seed);
    app::Progress progress("simulate", poses.size());
    std::string times;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      throw_if_interrupted();
      char name[32];
      std::snprintf(name, sizeof(name), "%06zu.bin", i);
      const sim::World now = traffic ? sim::with_traffic(world, poses, i) : world;
      // The sweep is centred on the scan's pose and time.
      const double half = 0.5 * sweep_s * drive.scan_rate_hz, at = static_cast<double>(i);
      const sim::Sweep sweep = sweep_s > 0 ? sim::Sweep{sim::pose_between(poses, at - half), sim::pose_between(poses, at + half)}
                                           : sim::Sweep{poses[i], poses[i]};
      write_kitti_bin((tmp / "velodyne" / name).string(), sim::scan(now, sweep, sensor, rng), 0.0f);
      char t[32];
      std::snprintf(t, sizeof(t), "%.6f\n", static_cast<double>(i) / drive.scan_rate_hz);
      times += t;
      progress.update(i + 1, "");
    }
    progress.done();
    write_kitti_poses((tmp / "poses.txt").string(), odometry);  // what the robot believes
    write_kitti_poses((tmp / "gt_poses.txt").string(), poses);  // where it was
    write_world((tmp / "world.txt").string(), world);           // what stands still
    write_atomically((tmp / "times.txt").string(), [&](std::ostream& o) { o << times; });
    write_atomically((tmp / kMarker).string(), [&](std::ostream& o) { o << "seed " << seed << "\n"; });
    fs::remove_all(out);
    fs::rename(tmp, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  std::printf(
      "simulated %zu %s scans into %s (seed %llu, range noise %.3f m, wheel scale %.3f, gyro scale %.3f, "
      "gyro walk %.4f rad/s/sqrt(s), tilt %.1f deg, elevation error %.3f deg, sweep %.3f s%s%s)\n",
      poses.size(), street ? "64-beam street" : "RS-16 room", out.string().c_str(),
      static_cast<unsigned long long>(seed), sensor.range_noise_m, odo.wheel_scale, odo.gyro_scale, odo.gyro_walk,
      drive.mount_pitch_deg, sensor.elevation_error_deg, sweep_s, traffic ? ", traffic" : "", body ? ", the car's body" : "");
  return 0;
}

}  // namespace esoc::cli
