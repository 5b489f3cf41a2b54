// Registration over the simulated room's loop and a standing sensor's real
// scans: faults ridden out, maps kept right, poses from the scans alone.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "eval/trajectory_error.hpp"
#include "io/sequence.hpp"
#include "sim/trajectory.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// Scans and odometry a robot can send when something is wrong: an empty
// scan, one point, all NaN, one point repeated over a whole scan (no
// structure), a bare wall, a scan of somewhere else (kidnapped), and
// odometry that jumps 10 m and stays off. Each bad scan falls back to the prior and says why,
// the jump is ignored and counted, and the run goes on; both backends agree
// bit for bit.
struct FaultRun {
  std::vector<ScanRecord> records;
  std::vector<Pose3> truth;
};

FaultRun run_with_faults(const RealisticLoop& loop, const std::string& backend, bool with_odometry) {
  sim::World corridor;
  corridor.room = Eigen::Vector3d(40, 2, 2.5);
  Pipeline pipeline = pipeline_on(backend, reg_params());
  FaultRun run;
  for (std::size_t i = 0; i < 70; ++i) {
    std::vector<float> scan = loop.scans[i];
    if (i == 20) scan.clear();
    if (i == 21) scan = {1.0f, 0.5f, 0.2f};
    if (i == 22) scan.assign(3000, std::nanf(""));
    if (i == 23)
      for (std::size_t k = 0; k < scan.size(); ++k) scan[k] = k % 3 == 0 ? 1.0f : 0.3f;
    if (i == 24) {  // a wall 1.5 m ahead, nothing else
      scan.clear();
      for (int y = -20; y <= 20; ++y)
        for (int z = 0; z <= 20; ++z) scan.insert(scan.end(), {1.5f, 0.05f * y, 0.05f * z});
    }
    if (i == 45) scan = scan_at(corridor, moved(start(), 15, -0.5, 0, 0), 5);
    Pose3 odometry = loop.truth[i];
    if (i >= 30) odometry.translation().x() += 10;  // a wheel-odometry reset
    run.truth.push_back(loop.truth[i]);
    run.records.push_back(pipeline.process(i, scan, with_odometry ? std::optional<Pose3>(odometry) : std::nullopt));
  }
  return run;
}

TEST(Registration, BadScansAndAnOdometryJumpFallBackAndAreCounted) {
  const RealisticLoop loop;
  for (const bool with_odometry : {true, false}) {
    const FaultRun ref = run_with_faults(loop, "reference", with_odometry),
                   cl = run_with_faults(loop, "opencl", with_odometry);
    ASSERT_EQ(ref.records.size(), cl.records.size());
    for (std::size_t i = 0; i < ref.records.size(); ++i) {
      const ScanRecord &r = ref.records[i], &c = cl.records[i];
      EXPECT_TRUE(same_pose_bits(r.pose, c.pose)) << i;
      EXPECT_EQ(r.counters, c.counters) << i;
      EXPECT_EQ(r.outcome, c.outcome) << i;
      EXPECT_EQ(r.registration.fallback == nullptr, c.registration.fallback == nullptr) << i;
      EXPECT_TRUE(r.pose.matrix().allFinite()) << i;
    }
    for (const std::size_t i : {20, 21, 22, 23, 24, 45}) {
      const ScanRecord& r = ref.records[i];
      ASSERT_TRUE(r.registration.ran) << i;
      EXPECT_NE(r.registration.fallback, nullptr) << "scan " << i << " (odometry " << with_odometry << ")";
    }
    // The jump: the prior ignores that one odometry step and the steps after
    // it are motion again, so the run stays on the map it made (not 10 m off).
    for (std::size_t i = 0; i < ref.records.size(); ++i) {
      EXPECT_EQ(ref.records[i].registration.odometry_jump, with_odometry && i == 30) << i;
      // Without odometry the map is in the first scan's frame.
      const Pose3 truth = with_odometry ? ref.truth[i] : ref.truth.front().inverse() * ref.truth[i];
      if (i >= 25) {
        EXPECT_LT((ref.records[i].pose.translation() - truth.translation()).norm(), 0.05) << i;
      }
    }
    std::printf("[ faults ] odometry %s: fallbacks", with_odometry ? "given" : "none");
    for (std::size_t i = 0; i < ref.records.size(); ++i)
      if (ref.records[i].registration.fallback) std::printf(" %zu:%s", i, ref.records[i].registration.fallback);
    std::printf("\n");
  }
}

TEST(Registration, TheRealisticLoopsMapIsAtLeastFiveTimesBetter) {
  const RealisticLoop loop;
  Params off = reg_params(Registration::Off);
  const double without = loop.map(off, &loop.odometry).first;
  for (const Registration mode : {Registration::SixDof, Registration::Planar}) {
    const double with = loop.map(reg_params(mode), &loop.odometry).first;
    EXPECT_GT(without, 0.3);
    EXPECT_LT(with * 5, without) << "without " << without << ", with " << with;
  }
}

// Within 2 m a scan sees a wall and a table: what registration solves there
// is noisy, and must not add up from scan to scan (the prior counts the
// odometry from the last keyframe and keeps its height, roll and pitch,
// core/registration/motion_prior.hpp), nor slide where a voxel face cuts a wall
// (esoc_fit_plane).
TEST(Registration, AtTwoMetresRegistrationKeepsTheRealisticLoopsMapRight) {
  const RealisticLoop loop;
  for (const Registration mode : {Registration::Planar, Registration::SixDof}) {
    Params p = reg_params(mode);
    p.scan.max_range_m = 2;
    const double error = loop.map(p, &loop.odometry).first;
    std::printf("[ 2 m ] %s registration: %.2f %% of the map off the surface\n",
                mode == Registration::Planar ? "planar" : "6-DoF", 100 * error);
    EXPECT_LT(error, 0.01);
  }
}

// With exact poses there is nothing to correct: what registration moves,
// the map takes on. At 2 m a scan sees little; measured to the voxels' own
// points, which a wall on a voxel face leaves off it on either side, the
// scans slid along the robot's path between keyframes: 13.6 % of this
// loop's map off the surface, against 0.09 % without registration.
TEST(Registration, AtTwoMetresOnExactPosesRegistrationKeepsTheMapAsRight) {
  const RealisticLoop loop;
  Params p = reg_params(Registration::Off);
  p.scan.max_range_m = 2;
  const double without = loop.map(p, &loop.truth).first;
  p.registration.mode = Registration::SixDof;
  const double with = loop.map(p, &loop.truth).first;
  std::printf("[ 2 m, exact poses ] %.2f %% of the map off the surface, %.2f %% without registration\n", 100 * with,
              100 * without);
  EXPECT_LT(with, without + 0.01);
}

TEST(Registration, ALoopWithNoPosesMapsWithRegistrationAlone) {
  const RealisticLoop loop;
  const auto [error, used] = loop.map(reg_params(), nullptr);
  EXPECT_LT(error, 0.05);
  const eval::TrajectoryError t = eval::trajectory_error(used, loop.truth);
  EXPECT_LT(t.ate_aligned_m, 0.02);
  Pipeline no_registration = pipeline_on("reference", reg_params(Registration::Off));
  EXPECT_THROW(no_registration.process(0, loop.scans[0], std::nullopt), std::invalid_argument);
}

// Real scans from scans alone: a VLP-16 and an RS-Helios-16P standing still
// (tests/data/nebula_16beam, consecutive sweeps 0.1 s apart), mapped at
// 10 m with no poses. The first scan makes the map; every later one is
// registered to it from a still sensor's prediction and must stay where it
// is, within the sensors' own noise. Equal poses on both backends. Prints
// the largest offsets (docs/registration.md quotes them).
TEST(Registration, AStandingSensorsRealScansAloneStayPut) {
  struct Case {
    const char* folder;
    double max_mm, max_deg;
  };
  for (const Case& c : {Case{"nebula_16beam/vlp16", 5, 0.1}, Case{"nebula_16beam/helios16p", 6, 0.3}}) {
    SequenceOptions options;
    options.poses_optional = true;
    const Sequence seq = Sequence::open(test_data(c.folder), options);
    ASSERT_FALSE(seq.has_poses());
    Params p = reg_params();
    p.scan.max_range_m = 10;
    std::vector<std::vector<float>> scans;
    for (std::size_t i = 0; i < seq.size(); ++i) scans.push_back(seq.load(i));
    std::vector<Pose3> poses[2];
    const char* backends[2] = {"reference", "opencl"};
    for (int b = 0; b < 2; ++b) {
      Pipeline pipeline = pipeline_on(backends[b], p);
      for (std::size_t i = 0; i < scans.size(); ++i) poses[b].push_back(pipeline.process(i, scans[i], std::nullopt).pose);
    }
    double worst_mm = 0, worst_deg = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      EXPECT_TRUE(same_pose_bits(poses[0][i], poses[1][i])) << c.folder << " " << i;
      worst_mm = std::max(worst_mm, 1000 * poses[0][i].translation().norm());
      worst_deg = std::max(worst_deg, angle_deg(poses[0][i], Pose3::Identity()));
    }
    std::printf("%s: %zu scans, at most %.1f mm and %.3f deg from the first\n", c.folder, scans.size(), worst_mm,
                worst_deg);
    EXPECT_LT(worst_mm, c.max_mm) << c.folder;
    EXPECT_LT(worst_deg, c.max_deg) << c.folder;
  }
}

}  // namespace
}  // namespace esoc::test
