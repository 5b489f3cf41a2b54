// A car's 64-beam scans alone on the simulated street (docs/registration.md):
// at speed, beside a convoy, through an elevation error.
#include <cmath>
#include <cstdio>
#include <random>

#include "core/param_table.hpp"
#include "eval/quality.hpp"
#include "eval/trajectory_error.hpp"
#include "sim/lidar.hpp"
#include "sim/street.hpp"
#include "sim/world.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// A car on the simulated street, from its 64-beam scans alone (no poses),
// mapped as street_params() maps it, four street layouts, 3 s of driving
// each: from the start, accelerating from 4 to 10 m/s (scans 0.4-0.9 m
// apart), and from 3 s in, at 10 m/s (1 m apart: beyond the search's reach
// of 0.6 m, the coarse levels' to find). On both backends, the same poses.
TEST(Registration, ACarsScansAloneMapAStreetAtSpeed) {
  const Params p = street_params();
  const std::vector<Pose3> drive = sim::drive_down_street();
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.range_noise_m = 0.02;
  for (std::uint64_t run = 0; run < 8; ++run) {
    const std::uint64_t seed = 1 + run / 2;
    const std::ptrdiff_t start = run % 2 == 0 ? 0 : 30;
    SCOPED_TRACE(testing::Message() << "street " << seed << " from scan " << start);
    const std::vector<Pose3> truth(drive.begin() + start, drive.begin() + start + 30);
    const sim::World street = sim::street(seed);
    std::mt19937_64 rng(seed);
    std::vector<std::vector<float>> scans;
    for (const Pose3& pose : truth) scans.push_back(sim::scan(street, pose, sensor, rng));
    std::vector<Pose3> used[2];
    for (int b = 0; b < 2; ++b) {
      Pipeline pipeline = pipeline_on(b == 0 ? "reference" : "opencl", p);
      for (std::size_t i = 0; i < scans.size(); ++i) {
        const ScanRecord r = pipeline.process(i, scans[i], std::nullopt);
        EXPECT_STREQ(r.registration.fallback, i == 0 ? "empty map" : nullptr) << i;
        EXPECT_FALSE(r.registration.other_start) << i;  // the prior's start is the world's
        used[b].push_back(r.pose);
      }
    }
    for (std::size_t i = 0; i < truth.size(); ++i)
      EXPECT_TRUE(same_pose_bits(used[0][i], used[1][i])) << i;
    const eval::TrajectoryError t = eval::trajectory_error(used[0], truth);
    EXPECT_LT(t.ate_aligned_m, 0.02);
    EXPECT_LT(t.relative[1].translation_pct, 0.3);  // per 10 m
  }
}

// A convoy, a car 8 m ahead and one 10 m behind at the car's speed, with
// oncoming cars: still in the LiDAR's frame, its faces held the second scan
// of the scans alone at "no motion", and the constant-velocity guess kept
// it (25 m ATE over the drive). Aligned also from starts a search's reach
// around the prior, the world's pose has the most support.
TEST(Registration, AConvoyMovingWithTheCarIsNotTakenForTheWorld) {
  const Params p = street_params();
  const std::vector<Pose3> drive = sim::drive_down_street();
  const std::vector<Pose3> truth(drive.begin(), drive.begin() + 30);
  const std::vector<std::vector<float>> scans = street_scans(sim::sixty_four_beams(), truth.size(), true);
  std::vector<Pose3> used[2];
  for (int b = 0; b < 2; ++b) {
    Pipeline pipeline = pipeline_on(b == 0 ? "reference" : "opencl", p);
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const ScanRecord r = pipeline.process(i, scans[i], std::nullopt);
      EXPECT_EQ(r.registration.other_start, i == 1) << i;  // the only scan with no motion known
      used[b].push_back(r.pose);
    }
  }
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_TRUE(same_pose_bits(used[0][i], used[1][i])) << i;
  const eval::TrajectoryError t = eval::trajectory_error(used[0], truth);
  EXPECT_LT(t.ate_aligned_m, 0.02);
  EXPECT_LT(t.relative[1].translation_pct, 0.3);  // per 10 m
  // The second scan moved as the car did (0.40 m), not as the convoy (0).
  EXPECT_NEAR((used[0][1].translation() - used[0][0].translation()).norm(),
              (truth[1].translation() - truth[0].translation()).norm(), 0.03);
}

// The street seen by a LiDAR whose beams fire 0.205 degrees above what it
// reports (KITTI's HDL-64E): the road at 30 m lies 0.11 m low, and the car
// registered from its scans alone sinks into it, scan by scan. With the
// correction it follows as a calibrated sensor does, on both backends.
TEST(Registration, AStreetSeenWithAnElevationErrorMapsOnceCorrected) {
  const Params p = street_params();
  const std::vector<Pose3> drive = sim::drive_down_street();
  const std::vector<Pose3> truth(drive.begin(), drive.begin() + 60);
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.elevation_error_deg = 0.205;
  const std::vector<std::vector<float>> scans = street_scans(sensor, truth.size(), false);
  auto poses = [&](const char* backend, double correction_deg) {
    Params q = p;
    q.scan.elevation_correction_deg = correction_deg;
    Pipeline pipeline = pipeline_on(backend, q);
    std::vector<Pose3> out;
    for (std::size_t i = 0; i < scans.size(); ++i) out.push_back(pipeline.process(i, scans[i], std::nullopt).pose);
    return out;
  };
  const std::vector<Pose3> corrected = poses("reference", 0.205);
  const std::vector<Pose3> on_opencl = poses("opencl", 0.205);
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_TRUE(same_pose_bits(corrected[i], on_opencl[i])) << i;
  const eval::TrajectoryError bent = eval::trajectory_error(poses("reference", 0), truth);
  const eval::TrajectoryError fixed = eval::trajectory_error(corrected, truth);
  std::printf("elevation error 0.205 deg: ATE from the first pose %.3f m uncorrected, %.3f m corrected\n",
              bent.ate_first_m, fixed.ate_first_m);
  EXPECT_GT(bent.ate_first_m, 0.1);
  EXPECT_LT(fixed.ate_first_m, 0.03);
  EXPECT_LT(fixed.ate_aligned_m, 0.02);
}

// A car whose own roof and bonnet are in its scans (a fifth of the points,
// 0.4-2.5 m from the sensor, moving with it), from its scans alone: the
// body's voxels trail along the drive in the map. Its box (--self-box)
// or a blind zone past it (--min-range) drops them, counted, and the map
// lies on the street; the same poses on both backends.
TEST(Registration, ACarsOwnBodyIsDroppedAndLeavesNoTrailInTheMap) {
  const std::vector<Pose3> drive = sim::drive_down_street();
  const std::vector<Pose3> truth(drive.begin(), drive.begin() + 30);
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.body = sim::car_body();
  const std::vector<std::vector<float>> scans = street_scans(sensor, truth.size(), false);
  const sim::World street = sim::street(1);
  const eval::SurfaceDistance surface = [&](const Eigen::Vector3d& q) { return sim::surface_distance(street, q); };
  struct Run {
    double error = 0;
    std::vector<Pose3> poses;
    std::uint64_t boxed = 0;
  };
  auto run = [&](const char* backend, const std::vector<ParamSetting>& extra) {
    std::vector<ParamSetting> settings = {{"engine", "hash"}, {"range", "30"}, {"floor", "-100"}};
    settings.insert(settings.end(), extra.begin(), extra.end());
    Pipeline pipeline = pipeline_on(backend, resolve_params(settings));
    Run out;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const ScanRecord r = pipeline.process(i, scans[i], std::nullopt);
      out.poses.push_back(r.pose);
      out.boxed += r.counters[ESOC_C_SELF_BOX] + r.counters[ESOC_C_BLIND_ZONE];
    }
    const std::vector<float> m = transform_points(pipeline.map(Frame::World), truth.front());
    out.error = eval::assess(m, surface, m, {}).error_share;
    return out;
  };
  const Run body = run("reference", {});
  const Run boxed = run("reference", {{"self-box", "-1.3,-0.9,-2,2.4,0.9,-0.3"}});
  const Run blind = run("reference", {{"min-range", "2.6"}});
  const Run boxed_cl = run("opencl", {{"self-box", "-1.3,-0.9,-2,2.4,0.9,-0.3"}});
  std::printf("the car's body: %.2f %% of the map off the street; dropped by its box %.2f %%, by a 2.6 m blind zone "
              "%.2f %%\n", 100 * body.error, 100 * boxed.error, 100 * blind.error);
  EXPECT_GT(body.error, 0.03);
  EXPECT_LT(boxed.error, 0.01);
  EXPECT_LT(blind.error, 0.01);
  EXPECT_GT(boxed.boxed, 20000u * scans.size() / 2);  // the body's returns, every scan's
  for (const Run* r : {&boxed, &blind}) {
    const eval::TrajectoryError t = eval::trajectory_error(r->poses, truth);
    EXPECT_LT(t.ate_aligned_m, 0.02);
  }
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_TRUE(same_pose_bits(boxed.poses[i], boxed_cl.poses[i])) << i;
}

// A car's scans at 2 Hz from its scans alone: every fifth of the drive's
// 10 Hz scans, 2.25 to 5 m apart as the car speeds up from 4.5 to 10 m/s,
// mapped with the defaults its first scan gives. With no motion known the
// coarse levels find the second scan's step, and with the scans' times the
// constant-velocity guess is known to be off by what the car's acceleration
// makes of half a second, beyond the search's reach: the coarse levels look
// first at every scan. Without the times the guess is taken as good and the
// car is lost. Every seed; both backends the same poses.
TEST(Registration, ACarAtTwoHertzIsFollowedFromItsSecondScan) {
  const std::vector<Pose3> drive = sim::drive_down_street();
  sim::Lidar sensor = sim::sixty_four_beams();
  sensor.range_noise_m = 0.02;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(testing::Message() << "street " << seed);
    const sim::World street = sim::street(seed);
    std::mt19937_64 rng(seed);
    std::vector<Pose3> truth;
    std::vector<std::vector<float>> scans;
    for (std::size_t i = 0; i < drive.size(); i += 5) {
      truth.push_back(drive[i]);
      scans.push_back(sim::scan(street, drive[i], sensor, rng));
    }
    const Params p = resolve_params({{"engine", "hash"}}, &scans.front());
    auto run = [&](const char* backend, bool times) {
      Pipeline pipeline = pipeline_on(backend, p);
      std::vector<Pose3> used;
      for (std::size_t i = 0; i < scans.size(); ++i)
        used.push_back(
            pipeline.process(i, scans[i], std::nullopt, times ? 0.5 * static_cast<double>(i) : std::nan("")).pose);
      return used;
    };
    const std::vector<Pose3> ref = run("reference", true), cl = run("opencl", true);
    for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_TRUE(same_pose_bits(ref[i], cl[i])) << i;
    const eval::TrajectoryError t = eval::trajectory_error(ref, truth);
    std::printf("street %d at 2 Hz: ATE %.3f m aligned, %.2f %% per 10 m\n", static_cast<int>(seed), t.ate_aligned_m,
                t.relative[1].translation_pct);
    EXPECT_LT(t.ate_aligned_m, 0.02);
    EXPECT_LT(t.relative[1].translation_pct, 0.3);
    if (seed == 1) {  // without the times, lost
      EXPECT_GT(eval::trajectory_error(run("reference", false), truth).ate_aligned_m, 1.0);
    }
  }
}

}  // namespace
}  // namespace esoc::test
