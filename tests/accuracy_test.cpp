// Map accuracy of the pipeline on simulated sequences, scored by the
// evaluator against the simulator's world.
#include "eval/evaluate.hpp"
#include "sim/odometry.hpp"
#include "core/pipeline.hpp"
#include "sim/lidar.hpp"
#include "support/support.hpp"
#include "sim/trajectory.hpp"

namespace esoc::test {
namespace {

struct Simulated {
  sim::World world;
  std::vector<Pose3> truth, odometry;
  std::vector<std::vector<float>> scans;
};

Simulated simulate(const sim::Drive& drive, const sim::OdometryErrors& errors, double range_noise) {
  Simulated s;
  s.world = sim::furnished_room(1);
  s.truth = sim::loop_around_table(drive);
  s.odometry = sim::dead_reckon(s.truth, errors, 1);
  std::mt19937_64 rng(1);
  sim::Lidar sensor;
  sensor.range_noise_m = range_noise;
  for (const auto& pose : s.truth) s.scans.push_back(sim::scan(s.world, pose, sensor, rng));
  return s;
}

eval::Evaluation map_and_evaluate(const Simulated& s, const Params& p) {
  Pipeline pipeline = pipeline_on("reference", p);
  for (std::size_t i = 0; i < s.scans.size(); ++i) pipeline.process(i, s.scans[i], s.odometry[i]);
  MemorySource source(s.scans, s.truth);
  return eval::evaluate(pipeline.map(Frame::World), source, s.odometry, s.truth, eval::mapped_scans(s.odometry, p),
                        s.world, p, eval::QualityOptions{});
}

TEST(Accuracy, CleanSequenceAtTwoMetresIsAccurateAndCovered) {
  const eval::Evaluation e = map_and_evaluate(simulate(sim::Drive{}, {}, 0.0), Params{});
  EXPECT_LE(e.map.error_share, 0.01);
  EXPECT_GE(e.map.coverage_share, 0.90);
  EXPECT_GT(e.mapped_scans, 80u);
}

TEST(Accuracy, OdometryDriftRaisesTheError) {
  sim::OdometryErrors drift;
  drift.wheel_scale = 0.02;
  drift.gyro_scale = 0.01;
  const eval::Evaluation clean = map_and_evaluate(simulate(sim::Drive{}, {}, 0.0), Params{});
  const eval::Evaluation drifting = map_and_evaluate(simulate(sim::Drive{}, drift, 0.0), Params{});
  EXPECT_GT(drifting.map.error_share, clean.map.error_share + 0.1);
}

TEST(Accuracy, SixDofIsNoWorseThanPlanarWithATiltedSensor) {
  sim::Drive tilted;
  tilted.mount_pitch_deg = 8.0;
  const Simulated s = simulate(tilted, {}, 0.0);
  Params planar, six_dof;
  six_dof.paper.map_transform_6dof = true;
  const eval::Evaluation a = map_and_evaluate(s, planar), b = map_and_evaluate(s, six_dof);
  EXPECT_LE(b.map.error_share, a.map.error_share);
  EXPECT_LE(b.map.error_share, 0.01);
  EXPECT_GT(a.map.error_share, 0.05);  // the planar transform cannot follow a tilted frame
}

TEST(Odometry, WithoutErrorsTheBeliefIsTheTruthAndWithThemItDrifts) {
  const auto truth = sim::loop_around_table(sim::Drive{});
  EXPECT_TRUE(sim::dead_reckon(truth, {}, 1).back().isApprox(truth.back()));
  sim::OdometryErrors wheel;
  wheel.wheel_scale = 0.05;
  const auto believed = sim::dead_reckon(truth, wheel, 1);
  // The first straight run (4 m along x) comes out 5 % long.
  const std::size_t first_corner = 160;
  EXPECT_NEAR(believed[first_corner].translation().x() - 1.5, 1.05 * (truth[first_corner].translation().x() - 1.5), 1e-9);
  sim::OdometryErrors walk;
  walk.gyro_walk = 0.01;
  EXPECT_TRUE(sim::dead_reckon(truth, walk, 7).back().isApprox(sim::dead_reckon(truth, walk, 7).back()));
  EXPECT_FALSE(sim::dead_reckon(truth, walk, 7).back().isApprox(sim::dead_reckon(truth, walk, 8).back()));
}

}  // namespace
}  // namespace esoc::test
