// Scan-to-map registration (docs/registration.md): the same systems and
// poses on both backends, what it recovers, and where it holds to the prior.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "quality.hpp"
#include "hash_engine.hpp"
#include "odometry.hpp"
#include "registration.hpp"
#include "sequence.hpp"
#include "lidar.hpp"
#include "scan_source.hpp"
#include "street.hpp"
#include "support.hpp"
#include "trajectory.hpp"
#include "trajectory_error.hpp"

namespace esoc::test {
namespace {

Params reg_params(Registration mode = Registration::SixDof) {
  Params p = hash_engine_defaults(Params{});
  p.max_range_m = 5;
  p.map_capacity = 1 << 16;
  p.registration = mode;
  return p;
}

// The world-frame offset registration corrects: translation, then yaw,
// pitch and roll about the sensor's position.
Pose3 moved(const Pose3& pose, double dx, double dy, double dz, double yaw_deg, double pitch_deg = 0,
            double roll_deg = 0) {
  const double k = M_PI / 180;
  Pose3 out = pose;
  out.linear() = (Eigen::AngleAxisd(yaw_deg * k, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_deg * k, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_deg * k, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix() *
                 pose.linear();
  out.translation() += Eigen::Vector3d(dx, dy, dz);
  return out;
}

std::vector<float> scan_at(const sim::World& world, const Pose3& pose, std::uint64_t seed, double noise = 0) {
  std::mt19937_64 rng(seed);
  sim::Lidar sensor;
  sensor.range_noise_m = noise;
  return sim::scan(world, pose, sensor, rng);
}

// An engine whose map holds the scans taken at `poses`.
std::unique_ptr<HashEngine> mapped(const std::string& backend, const Params& p, const sim::World& world,
                                   const std::vector<Pose3>& poses) {
  auto engine = std::make_unique<HashEngine>(p, make_hash(backend, p));
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const ScanPose at{poses[i], poses[i], planar(poses[i]), planar(poses[i])};
    const std::vector<float> scan = scan_at(world, poses[i], 100 + i);  // read until finish()
    engine->run(i == 0 ? Outcome::Init : Outcome::Integrated, scan, at);
    engine->finish(nullptr);
  }
  return engine;
}

::testing::AssertionResult same_pose_bits(const Pose3& a, const Pose3& b) {
  if (std::memcmp(a.matrix().data(), b.matrix().data(), sizeof(double) * 16) == 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n" << a.matrix() << "\n!=\n" << b.matrix();
}

double angle_deg(const Pose3& a, const Pose3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI;
}

Pose3 start() { return sim::loop_around_table(sim::Drive{}).front(); }

TEST(Registration, SystemsAndPosesAreEqualOnBothBackends) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  const Params p = reg_params();
  auto ref = mapped("reference", p, world, {loop[0], loop[20]});
  auto cl = mapped("opencl", p, world, {loop[0], loop[20]});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-0.04, 0.04), a(-1.0, 1.0);
  for (int k = 0; k < 4; ++k) {
    const Pose3 truth = loop[5 + 4 * k];
    const std::vector<float> points = registration_points(p, scan_at(world, truth, 200 + k, 0.02));
    ref->backend().set_registration_points(points);
    cl->backend().set_registration_points(points);
    const Pose3 at = moved(truth, d(rng), d(rng), d(rng), a(rng), a(rng), a(rng));
    const RegistrationSystem s = ref->backend().registration_system(rigid_of(at), 0.01f, 0.0011f);
    EXPECT_GT(s[ESOC_REG_N], 500);
    EXPECT_EQ(s, cl->backend().registration_system(rigid_of(at), 0.01f, 0.0011f)) << "pose " << k;
    const std::vector<float> scan = scan_at(world, truth, 300 + k, 0.02);
    const RegistrationResult r = ref->align(scan, at), c = cl->align(scan, at);
    EXPECT_TRUE(same_pose_bits(r.pose, c.pose)) << "pose " << k;
    EXPECT_EQ(r.iterations, c.iterations);
    EXPECT_EQ(r.correspondences, c.correspondences);
  }
  EXPECT_TRUE(same_bits(ref->map(Frame::World, loop[0]), cl->map(Frame::World, loop[0])));
}

TEST(Registration, AKnownOffsetBetweenTwoScansIsRecovered) {
  // A sensor pitched 30 degrees and rolled 15, the floor in the map (no floor
  // cut): floor, walls and ceiling fix all six directions.
  const sim::World world = sim::furnished_room(3);
  Params p = reg_params();
  p.floor_z_m = -5;
  p.registration_iterations = 30;
  const Pose3 a = moved(start(), 0, 0, 0, 0, 30, 15), b = moved(a, 0.10, 0.02, 0, 3);
  auto engine = mapped("reference", p, world, {a});
  const Pose3 prior = moved(b, 0.03, -0.02, 0.01, 0.5, 0.2, -0.2);
  const RegistrationResult r = engine->align(scan_at(world, b, 9), prior);
  EXPECT_EQ(r.fallback, nullptr);
  EXPECT_LT((r.pose.translation() - b.translation()).norm(), 0.001) << r.pose.translation().transpose();
  EXPECT_LT(angle_deg(r.pose, b), 0.01);
  EXPECT_GT(r.correction_m, 0.03);
}

// The reported residual is the weighted RMS of the point-to-plane distances:
// a scan with 2 cm range noise, registered to a noise-free map of the same
// place, has residuals of about that noise times the cosine of incidence.
TEST(Registration, TheResidualIsThePointToPlaneSpreadOfTheScansNoise) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  const Params p = reg_params();
  auto engine = mapped("reference", p, world, {loop[0], loop[10]});
  for (const double noise : {0.01, 0.02}) {
    const RegistrationResult r = engine->align(scan_at(world, loop[5], 11, noise), moved(loop[5], 0.02, 0, 0, 0.5));
    EXPECT_EQ(r.fallback, nullptr);
    EXPECT_GT(r.residual_m, 0.3 * noise) << noise;
    EXPECT_LT(r.residual_m, 1.0 * noise) << noise;
  }
}

TEST(Registration, AnEmptyMapFallsBackToThePrior) {
  const Params p = reg_params();
  HashEngine engine(p, make_hash("reference", p));
  const Pose3 prior = moved(start(), 0.1, 0, 0, 2);
  const RegistrationResult r = engine.align(scan_at(sim::furnished_room(1), start(), 1), prior);
  EXPECT_STREQ(r.fallback, "empty map");
  EXPECT_TRUE(same_pose_bits(r.pose, prior));
}

TEST(Registration, ACorridorHoldsItsLengthAtThePriorAndSaysSo) {
  // Two walls 2 m apart, 40 m long; the floor is cut and the ceiling out of
  // view: nothing fixes the position along the corridor, or the height.
  sim::World corridor;
  corridor.room = Eigen::Vector3d(40, 2, 2.5);
  Pose3 truth = Pose3::Identity();
  truth.translation() = Eigen::Vector3d(20, 1, 0.4);
  const Params p = reg_params();
  auto engine = mapped("reference", p, corridor, {truth});
  const Pose3 prior = moved(truth, 0.05, 0.03, 0, 1.0);
  const RegistrationResult r = engine->align(scan_at(corridor, truth, 4), prior);
  EXPECT_GE(r.held, 1u);
  EXPECT_NEAR(r.pose.translation().x(), prior.translation().x(), 1e-3);  // held, not jumped
  EXPECT_NEAR(r.pose.translation().y(), truth.translation().y(), 2e-3);  // across: corrected
  EXPECT_LT(angle_deg(r.pose, truth), 0.1);  // of the prior's 1 degree
}

TEST(Registration, AScanOfSomewhereElseFallsBackToThePrior) {
  // The map is of the room; the scan is of a corridor.
  const Params p = reg_params();
  auto engine = mapped("reference", p, sim::furnished_room(1), {start()});
  sim::World corridor;
  corridor.room = Eigen::Vector3d(40, 2, 2.5);
  const RegistrationResult r = engine->align(scan_at(corridor, moved(start(), 15, -0.5, 0, 0), 5), start());
  EXPECT_NE(r.fallback, nullptr);
  EXPECT_TRUE(same_pose_bits(r.pose, start()));
}

TEST(Registration, PlanarModeLeavesHeightRollAndPitchUntouched) {
  const sim::World world = sim::furnished_room(2);
  const Params p = reg_params(Registration::Planar);
  const Pose3 a = start(), b = moved(a, 0.05, 0, 0, 1);
  auto engine = mapped("reference", p, world, {a});
  const Pose3 prior = moved(b, 0.02, 0.02, 0.01, 0.5, 0.3, 0.3);
  const RegistrationResult r = engine->align(scan_at(world, b, 6), prior);
  EXPECT_EQ(r.fallback, nullptr);
  EXPECT_EQ(r.pose.translation().z(), prior.translation().z());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(r.pose.linear()(2, c), prior.linear()(2, c)) << c;
  EXPECT_LT((r.pose.translation().head<2>() - b.translation().head<2>()).norm(), 0.01);
}

// The angle between two poses' up axes: their difference in roll and pitch.
double tilt_error_deg(const Pose3& a, const Pose3& b) {
  const double c = a.linear().col(2).dot(b.linear().col(2));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
}

// At 5 m with the floor cut, height, roll and pitch are seen only by the
// walls' height spread and box tops (below the bound): with planar drift
// the odometry's tilt is weighed against what the scan sees, and an
// odometry tilted 0.4 degrees in roll and pitch is corrected by at least a
// fifth (from this one scan; the prior counts for more at 0.1 degrees);
// with no error allowed for it (0) it is held. The same poses on both
// backends.
TEST(Registration, AWeaklySeenTiltIsWeighedAgainstTheOdometrysErrorNotHeld) {
  const sim::World world = sim::furnished_room(2);
  const auto loop = sim::loop_around_table(sim::Drive{});
  Params p = reg_params();
  const Pose3 truth = loop[5], prior = moved(truth, 0.02, -0.01, 0.005, 0.5, 0.4, -0.4);
  const std::vector<float> scan = scan_at(world, truth, 12, 0.02);
  auto ref = mapped("reference", p, world, {loop[0], loop[10]});
  auto cl = mapped("opencl", p, world, {loop[0], loop[10]});
  const RegistrationResult r = ref->align(scan, prior), c = cl->align(scan, prior);
  EXPECT_TRUE(same_pose_bits(r.pose, c.pose));
  ASSERT_EQ(r.fallback, nullptr);
  EXPECT_GE(r.weighed, 1u);
  const double before = tilt_error_deg(prior, truth), after = tilt_error_deg(r.pose, truth);
  std::printf("tilt error weighed: %.3f -> %.3f degrees (%u directions weighed)\n", before, after, r.weighed);
  EXPECT_LT(after, 0.8 * before);

  p.odometry_tilt_error_deg = 0;
  const RegistrationResult held = mapped("reference", p, world, {loop[0], loop[10]})->align(scan, prior);
  ASSERT_EQ(held.fallback, nullptr);
  EXPECT_EQ(held.weighed, 0u);
  EXPECT_GE(held.held, 1u);
  // The held directions are mostly, not only, of height, roll and pitch.
  EXPECT_NEAR(tilt_error_deg(held.pose, Pose3::Identity()), tilt_error_deg(prior, Pose3::Identity()), 0.005);
  std::printf("tilt error held: %.3f degrees\n", tilt_error_deg(held.pose, truth));
}

// The simulated loop with TurtleBot-like odometry (esoc-lam simulate --realistic).
struct RealisticLoop {
  sim::World world = sim::furnished_room(1);
  std::vector<Pose3> truth = sim::loop_around_table(sim::Drive{}), odometry;
  std::vector<std::vector<float>> scans;
  RealisticLoop() {
    odometry = sim::dead_reckon(truth, {0.02, 0.01, 0.002, 0.1}, 1);
    std::mt19937_64 rng(1);
    sim::Lidar sensor;
    sensor.range_noise_m = 0.02;
    for (const auto& pose : truth) scans.push_back(sim::scan(world, pose, sensor, rng));
  }
  // The map's error share and the run's trajectory, mapped from `poses` (or none).
  std::pair<double, std::vector<Pose3>> map(const Params& p, const std::vector<Pose3>* poses) const {
    Pipeline pipeline = make_pipeline("reference", p);
    std::vector<Pose3> used;
    for (std::size_t i = 0; i < scans.size(); ++i)
      used.push_back(pipeline.process(i, scans[i], poses ? std::optional<Pose3>((*poses)[i]) : std::nullopt).pose);
    // Without poses the map is in the first scan's frame.
    const std::vector<float> m =
        poses ? pipeline.map(Frame::World) : transform_points(pipeline.map(Frame::World), truth.front());
    // Only the error against the world model is judged here; the map stands
    // in for the observed surface, which the coverage (not used) needs.
    const eval::SurfaceDistance surface = [this](const Eigen::Vector3d& q) { return sim::surface_distance(world, q); };
    return {eval::assess(m, surface, m, {}).error_share, used};
  }
};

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
  Pipeline pipeline = make_pipeline(backend, reg_params());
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
// motion_prior.hpp), nor slide where a voxel face cuts a wall
// (esoc_fit_plane).
TEST(Registration, AtTwoMetresRegistrationKeepsTheRealisticLoopsMapRight) {
  const RealisticLoop loop;
  for (const Registration mode : {Registration::Planar, Registration::SixDof}) {
    Params p = reg_params(mode);
    p.max_range_m = 2;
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
  p.max_range_m = 2;
  const double without = loop.map(p, &loop.truth).first;
  p.registration = Registration::SixDof;
  const double with = loop.map(p, &loop.truth).first;
  std::printf("[ 2 m, exact poses ] %.2f %% of the map off the surface, %.2f %% without registration\n", 100 * with,
              100 * without);
  EXPECT_LT(with, without + 0.01);
}

// A wall at x = 3, on a voxel face, seen with noise: the voxels on either
// side hold points 1 cm off it, each on its own side. A point on the
// wall is on the plane of either voxel (through the mean of its point and
// its neighbours' along the normal), not 1 cm off the voxel's point.
TEST(Registration, APlaneIsThroughItsNeighbourhoodNotThroughTheVoxelsPoint) {
  const float leaf = 0.05f, inv_leaf = 1 / leaf, spread = 0.01f;
  std::vector<esoc_map_slot> map(64);
  const std::uint32_t mask = static_cast<std::uint32_t>(map.size() - 1);
  for (esoc_map_slot& s : map) s.key = ESOC_EMPTY_KEY;
  std::uint32_t inside = 0, outside = 0;
  for (int side = -1; side <= 1; side += 2)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const esoc_p3f at{3.0f + side * spread, 1.025f + y * leaf, 0.525f + z * leaf};
        const esoc_u64 key = esoc_voxel_key(at, inv_leaf);
        const std::uint32_t slot = esoc_map_find(map.data(), key, mask);
        map[slot] = esoc_map_slot{key, at.x, at.y, at.z, 0, 0, 0, 0, 0.0f};
        if (y == 0 && z == 0) (side < 0 ? inside : outside) = slot;
      }
  for (const std::uint32_t slot : {inside, outside}) {
    esoc_fit_plane(map.data(), mask, slot);
    ASSERT_TRUE(esoc_has_plane(&map[slot]));
    const esoc_p3f n{map[slot].nx / ESOC_NORMAL_ONE, map[slot].ny / ESOC_NORMAL_ONE, map[slot].nz / ESOC_NORMAL_ONE};
    const esoc_p3f on_wall{3.0f, 1.03f, 0.52f};
    EXPECT_NEAR(std::abs(n.x), 1.0f, 1e-4f);
    EXPECT_NEAR(esoc_plane_residual(&map[slot], n, on_wall), 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(esoc_dot(n, esoc_sub(on_wall, esoc_slot_point(&map[slot])))), spread, 1e-6f);
  }
}

TEST(Registration, ALoopWithNoPosesMapsWithRegistrationAlone) {
  const RealisticLoop loop;
  const auto [error, used] = loop.map(reg_params(), nullptr);
  EXPECT_LT(error, 0.05);
  const eval::TrajectoryError t = eval::trajectory_error(used, loop.truth);
  EXPECT_LT(t.ate_aligned_m, 0.02);
  Pipeline no_registration = make_pipeline("reference", reg_params(Registration::Off));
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
    p.max_range_m = 10;
    std::vector<std::vector<float>> scans;
    for (std::size_t i = 0; i < seq.size(); ++i) scans.push_back(seq.load(i));
    std::vector<Pose3> poses[2];
    const char* backends[2] = {"reference", "opencl"};
    for (int b = 0; b < 2; ++b) {
      Pipeline pipeline = make_pipeline(backends[b], p);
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

// The street as the command line maps it at 30 m: the voxels it takes there
// (range / 100) and the road kept (--floor -100).
Params street_params() {
  Params p = hash_engine_defaults(Params{});
  p.max_range_m = 30;
  p.hash_leaf_m = default_hash_leaf_m(p.max_range_m);
  p.floor_z_m = -100;
  return p;
}

// The first `n` scans of the drive down street 1, with 2 cm range noise.
std::vector<std::vector<float>> street_scans(sim::Lidar sensor, std::size_t n, bool traffic) {
  sensor.range_noise_m = 0.02;
  const std::vector<Pose3> drive = sim::drive_down_street();
  const sim::World street = sim::street(1);
  std::mt19937_64 rng(1);
  std::vector<std::vector<float>> scans;
  for (std::size_t i = 0; i < n; ++i)
    scans.push_back(sim::scan(traffic ? sim::with_traffic(street, drive, i) : street, drive[i], sensor, rng));
  return scans;
}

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
      Pipeline pipeline = make_pipeline(b == 0 ? "reference" : "opencl", p);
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
    Pipeline pipeline = make_pipeline(b == 0 ? "reference" : "opencl", p);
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
    q.elevation_correction_deg = correction_deg;
    Pipeline pipeline = make_pipeline(backend, q);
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

// BALM's poses (bundle-adjusted: the truth here) with a drift added: every
// motion between consecutive scans gets a seeded error, its translation 3 %
// longer plus 1 cm (sigma) per axis, and a turn of 0.5 degrees (sigma) about
// z and 0.1 about x and y; the errors accumulate along the path.
std::vector<Pose3> drifted(const std::vector<Pose3>& truth, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double k = M_PI / 180;
  std::vector<Pose3> out{truth.front()};
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose3 step = truth[i - 1].inverse() * truth[i];
    const double e[6] = {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)};  // drawn in order
    step.translation() = 1.03 * step.translation() + 0.01 * Eigen::Vector3d(e[0], e[1], e[2]);
    step.linear() = (Eigen::AngleAxisd(0.5 * k * e[3], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(0.1 * k * e[4], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(0.1 * k * e[5], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix() *
                    step.linear();
    out.push_back(out.back() * step);
  }
  return out;
}

// A BALM folder's scans and poses, and the poses a pipeline uses on them
// from a prior.
struct Balm {
  explicit Balm(const std::string& folder) {
    const Sequence seq = Sequence::open(test_data(folder));
    for (std::size_t i = 0; i < seq.size(); ++i) {
      truth.push_back(seq.scan(i).pose);
      scans.push_back(seq.load(i));
    }
  }
  std::vector<ScanRecord> run(const Params& p, const std::vector<Pose3>& odometry) const {
    Pipeline pipeline = make_pipeline("reference", p);
    std::vector<ScanRecord> out;
    for (std::size_t i = 0; i < scans.size(); ++i) out.push_back(pipeline.process(i, scans[i], odometry[i]));
    return out;
  }
  std::vector<Pose3> truth;
  std::vector<std::vector<float>> scans;  // read by the engine until finish()
};

std::vector<Pose3> poses_of(const std::vector<ScanRecord>& records) {
  std::vector<Pose3> out;
  for (const ScanRecord& r : records) out.push_back(r.pose);
  return out;
}

// Within 5 m, BALM's scans see only the floor 1.5 m below the hand-held
// sensor (99 % of the points): height, roll and pitch are observable, x, y
// and yaw are not. Registration holds the latter at the prior, saying so,
// and lowers the height error; the map's floor, extended by each registered
// scan, drifts in tilt itself (nothing else fixes it), so neither height nor
// tilt come back to the truth (docs/registration.md has the figures).
TEST(Registration, BalmsFloorOnlyScansHoldXYAndYawAndLowerTheHeightError) {
  const Balm balm("balm_indoor_5m");
  auto height_rms = [&](const std::vector<Pose3>& poses) {
    double sum = 0;
    for (std::size_t i = 0; i < balm.truth.size(); ++i)
      sum += std::pow(poses[i].translation().z() - balm.truth[i].translation().z(), 2);
    return std::sqrt(sum / balm.truth.size());
  };
  Params p = reg_params();
  p.floor_z_m = -100;  // the sensor's frame is not level: no floor cut
  // A hand-held sensor's odometry, as the drift added; at the ground robot's
  // bound, which holds x, y and yaw on every scan (at the hand-held one,
  // 0.005, two scans solve one of them from the floor's unevenness).
  p.odometry_drift = OdometryDrift::SixDof;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Pose3> odometry = drifted(balm.truth, seed);
    const std::vector<ScanRecord> records = balm.run(p, odometry);
    for (std::size_t i = 1; i < records.size(); ++i) {
      EXPECT_EQ(records[i].registration.fallback, nullptr) << seed << " " << i;
      EXPECT_EQ(records[i].registration.held, 3u) << seed << " " << i;
    }
    EXPECT_LT(height_rms(poses_of(records)) * 1.2, height_rms(odometry)) << seed;
  }
}

// Within 15 m the hall's walls are in view, and the same drift is undone.
// x, y and yaw are then seen by the few of the 2048 registration points on
// walls, below the default bound on weakly seen directions (with it, 5.7 cm
// or more ATE is left): this hand-held sensor takes the lower bound. Prints
// the trajectory errors (docs/registration.md quotes them). Its odometry
// drifts in all six directions.
TEST(Registration, BalmsDriftedPosesAreRecoveredWithTheWallsInView) {
  const Balm balm("balm_indoor_15m");
  Params p = reg_params();
  p.max_range_m = 15;
  p.map_capacity = 1 << 20;
  p.floor_z_m = -100;
  p.odometry_drift = OdometryDrift::SixDof;
  p.registration_degeneracy = default_registration_degeneracy(p.odometry_drift);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Pose3> odometry = drifted(balm.truth, seed);
    const std::vector<ScanRecord> records = balm.run(p, odometry);
    const eval::TrajectoryError with = eval::trajectory_error(poses_of(records), balm.truth);
    const eval::TrajectoryError without = eval::trajectory_error(odometry, balm.truth);
    std::printf("seed %d: ATE aligned %.4f m, from the first %.4f m, RPE per 1 m %.2f %%, %.3f deg/m "
                "(drifted: %.4f, %.4f m, %.2f %%, %.3f deg/m)\n",
                static_cast<int>(seed), with.ate_aligned_m, with.ate_first_m, with.relative[0].translation_pct,
                with.relative[0].rotation_deg_per_m, without.ate_aligned_m, without.ate_first_m,
                without.relative[0].translation_pct, without.relative[0].rotation_deg_per_m);
    EXPECT_LT(with.ate_aligned_m, 0.02) << seed;
    EXPECT_LT(with.ate_aligned_m * 3, without.ate_aligned_m) << seed;
    EXPECT_LT(with.relative[0].translation_pct * 2, without.relative[0].translation_pct) << seed;
    EXPECT_LT(with.relative[0].rotation_deg_per_m * 2, without.relative[0].rotation_deg_per_m) << seed;
  }
}

TEST(Registration, ADegeneracyBoundOutsideZeroToOneIsRefusedNamingIt) {
  for (const bool planar : {false, true}) {
    Params p = reg_params();
    double& bound = planar ? p.registration_degeneracy_no_odometry : p.registration_degeneracy;
    const std::string name = planar ? "registration-degeneracy-no-odometry" : "registration-degeneracy:";
    for (const double bad : {0.0, -0.01, 1.0, std::nan("")}) {
      bound = bad;
      try {
        p.validate();
        ADD_FAILURE() << name << " " << bad << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
    bound = 0.005;
    EXPECT_NO_THROW(p.validate());
  }
}

TEST(Registration, TheStepBetweenTwoPosesMovesTheFirstOntoTheSecond) {
  const Pose3 from = moved(start(), 0.3, -0.2, 0.1, 20, 5, -3), to = moved(from, -0.05, 0.02, 0.01, -7, 2, 1);
  const Pose3 back = apply_step(from, step_between(from, to));
  EXPECT_LT((back.translation() - to.translation()).norm(), 1e-12);
  EXPECT_LT(angle_deg(back, to), 1e-9);
  EXPECT_LT(step_between(to, to).norm(), 1e-15);
}

TEST(Registration, ANegativeOrNonFiniteTiltErrorIsRefusedNamingIt) {
  Params p = reg_params();
  for (const double bad : {-0.001, std::nan(""), HUGE_VAL}) {
    p.odometry_tilt_error_deg = bad;
    try {
      p.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("odometry-tilt-error"), std::string::npos) << e.what();
    }
  }
  p.odometry_tilt_error_deg = 0;
  EXPECT_NO_THROW(p.validate());
}

// The system's term (a, b), a <= b, set to v.
void set_term(RegistrationSystem& s, int a, int b, double v) {
  s[esoc_reg_h_index(a, b)] = static_cast<std::int64_t>(v * ESOC_REG_ONE);
}

// The step with the default bounds, from an odometry prior or without one.
RegistrationStep default_step(const RegistrationSystem& s, Registration mode, bool odometry) {
  const Params p;
  return solve_step(s, mode, 1.0, odometry ? p.registration_degeneracy : p.registration_degeneracy_no_odometry,
                    p.registration_degeneracy);
}

TEST(Registration, TheStepSolvesWhatTheGeometryFixesAndHoldsTheRest) {
  // One term per direction: translation x and y seen, z not; rotations seen.
  RegistrationSystem s{};
  for (const int a : {0, 1, 3, 4, 5}) set_term(s, a, a, 100);
  s[ESOC_REG_G + 0] = static_cast<std::int64_t>(-1.0 * ESOC_REG_ONE);  // asks for +0.01 m on x
  s[ESOC_REG_G + 2] = static_cast<std::int64_t>(-5.0 * ESOC_REG_ONE);  // z: no curvature, must stay
  const RegistrationStep step = default_step(s, Registration::SixDof, true);
  EXPECT_FALSE(step.degenerate);
  EXPECT_EQ(step.held, 1u);
  EXPECT_NEAR(step.delta(0), 0.01, 1e-9);
  EXPECT_NEAR(step.delta(2), 0.0, 1e-12);
  EXPECT_TRUE(default_step(RegistrationSystem{}, Registration::Planar, true).degenerate);
}

TEST(Registration, WithoutOdometryAWeaklySeenYawIsSolvedAndAsWeakARollHeld) {
  // Translations seen (weight 300); pitch seen; roll and yaw each seen at
  // an eigenvalue of 0.02 per unit weight, between the two bounds.
  RegistrationSystem s{};
  for (const int a : {0, 1, 2, 4}) set_term(s, a, a, 100);
  set_term(s, 3, 3, 0.02 * 300);
  set_term(s, 5, 5, 0.02 * 300);
  s[ESOC_REG_G + 3] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // would be 0.01 rad of roll
  s[ESOC_REG_G + 5] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // asks for 0.01 rad of yaw
  EXPECT_EQ(default_step(s, Registration::SixDof, true).held, 2u);  // odometry: both held
  const RegistrationStep step = default_step(s, Registration::SixDof, false);
  EXPECT_EQ(step.held, 1u);
  EXPECT_NEAR(step.delta(3), 0.0, 1e-12);
  EXPECT_NEAR(step.delta(5), 0.01, 1e-7);  // 0.06 in units of 2^-24
}

TEST(Registration, AWeaklySeenRollIsWeighedAsTheScansInformationAgainstThePriors) {
  // Translations and pitch seen (weight 300); roll and yaw each at an
  // eigenvalue of 0.02 per unit weight, below the bound; residuals of 1 cm.
  RegistrationSystem s{};
  for (const int a : {0, 1, 2, 4}) set_term(s, a, a, 100);
  set_term(s, 3, 3, 0.02 * 300);
  set_term(s, 5, 5, 0.02 * 300);
  s[ESOC_REG_E] = static_cast<std::int64_t>(1e-4 * 300 * ESOC_REG_ONE);
  s[ESOC_REG_G + 3] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // solved alone: 0.01 rad of roll
  s[ESOC_REG_G + 5] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);
  const Params p;
  OutOfPlanePrior prior;
  prior.error_m = 0.005;
  // The scan's information 300 * 0.02 / 1e-4 = 60000, the prior's 1 / 0.005^2 = 40000.
  RegistrationStep step = solve_step(s, Registration::SixDof, 1.0, p.registration_degeneracy,
                                     p.registration_degeneracy, &prior);
  EXPECT_EQ(step.weighed, 1u);
  EXPECT_EQ(step.held, 1u);  // the yaw: x, y and yaw are the odometry's to drift in
  EXPECT_NEAR(step.delta(3), 0.01 * 0.6, 1e-6);
  EXPECT_NEAR(step.delta(5), 0.0, 1e-12);
  // Already 0.01 rad off the prior, where the scan wants 0.01 more: the
  // prior pulls back by its share, 0.4 of the offset.
  prior.offset(3) = 0.01;
  step = solve_step(s, Registration::SixDof, 1.0, p.registration_degeneracy, p.registration_degeneracy, &prior);
  EXPECT_NEAR(step.delta(3), 0.01 * 0.6 - 0.01 * 0.4, 1e-6);
  EXPECT_EQ(solve_step(s, Registration::SixDof, 1.0, p.registration_degeneracy, p.registration_degeneracy).weighed,
            0u);  // no prior given: held
}

}  // namespace
}  // namespace esoc::test
