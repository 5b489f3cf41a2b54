// Converged or not mapped (docs/registration.md, "Converged or not
// mapped"): a scan whose alignment ran to the iteration bound, or whose
// residual stands out from the recent scans', is reported and left out of
// the map, and the next scan starts from the best pose known.
#include <cmath>

#include <nlohmann/json.hpp>

#include "io/text.hpp"
#include "sim/trajectory.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// The first scans of the loop round the table, at 5 m, with registration.
struct Room {
  sim::World world = sim::furnished_room(4);
  std::vector<Pose3> loop = sim::loop_around_table(sim::Drive{});
};

TEST(Registration, AnAlignmentCutShortByTheIterationBoundIsNotMapped) {
  const Room room;
  Params p = reg_params();
  Pipeline pipeline = pipeline_on("reference", p);
  const ScanRecord first = pipeline.process(0, scan_at(room.world, room.loop[0], 1, 0.01), room.loop[0]);
  ASSERT_EQ(first.outcome, Outcome::Init);
  // Odometry 2 degrees and 6 cm off at a keyframe's distance: more than one
  // Gauss-Newton iteration's worth.
  Params short_of = p;
  short_of.registration.iterations = 1;
  Pipeline cut = pipeline_on("reference", short_of);
  cut.process(0, scan_at(room.world, room.loop[0], 1, 0.01), room.loop[0]);
  const Pose3 truth = room.loop[6], odometry = moved(truth, 0.06, 0, 0, 2);
  const ScanRecord r = cut.process(1, scan_at(room.world, truth, 2, 0.01), odometry);
  EXPECT_EQ(r.outcome, Outcome::Unconverged);
  EXPECT_EQ(r.registration.convergence, Convergence::IterationBound);
  EXPECT_EQ(r.registration.fallback, nullptr);
  EXPECT_EQ(r.map_size, first.map_size);  // nothing merged
  EXPECT_GT(r.registration.correction_m, 0.0);  // moved towards the truth: the best pose known
  // With the bound the parameters give, the same scan converges and is mapped.
  const ScanRecord whole = pipeline.process(1, scan_at(room.world, truth, 2, 0.01), odometry);
  EXPECT_EQ(whole.registration.convergence, Convergence::Converged);
  EXPECT_EQ(whole.outcome, Outcome::Integrated);
  EXPECT_GT(whole.map_size, first.map_size);
}

TEST(Registration, AScanWhoseResidualStandsOutIsNotMappedAndTheNextStartsFromTheKeyframe) {
  const Room room;
  Params p = reg_params();
  Pipeline pipeline = pipeline_on("reference", p);
  std::size_t i = 0;
  for (; i < 12; ++i) {  // the recent scans: 1 cm of range noise
    const ScanRecord r = pipeline.process(i, scan_at(room.world, room.loop[i], 10 + i, 0.01), room.loop[i]);
    ASSERT_EQ(r.registration.convergence, Convergence::Converged) << i;
  }
  // Ten times the noise: the alignment converges, on a residual about
  // twice the others'.
  const ScanRecord noisy = pipeline.process(i, scan_at(room.world, room.loop[i], 99, 0.10), room.loop[i]);
  EXPECT_EQ(noisy.registration.convergence, Convergence::WorseResidual) << noisy.registration.residual_m;
  EXPECT_EQ(noisy.outcome, Outcome::Unconverged);
  const ScanRecord next = pipeline.process(i + 1, scan_at(room.world, room.loop[i + 1], 100, 0.01), room.loop[i + 1]);
  EXPECT_EQ(next.registration.convergence, Convergence::Converged);
  EXPECT_NE(next.outcome, Outcome::Unconverged);
  EXPECT_LT((next.pose.translation() - room.loop[i + 1].translation()).norm(), 0.01);
}

// The report and the summary count them.
TEST(Registration, UnconvergedScansAreCountedInTheTotals) {
  const std::string seq = simulated("unconverged", 40);
  const std::string out = temp_dir("unconverged_map");
  const CliResult r = run_cli("map --engine hash --backend reference --range 5 --registration-iterations 1 --input " +
                              seq + " --out " + out + "/m.pcd --report " + out + "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not mapped, unconverged (iteration bound"), std::string::npos) << r.output;
  const auto report = nlohmann::json::parse(read_file(out + "/r.json"));
  const auto& totals = report.at("totals");
  const std::size_t unconverged = totals.at("outcomes").at("unconverged");
  EXPECT_GT(unconverged, 0u);
  EXPECT_EQ(totals.at("registration").at("unconverged").at("iteration bound"), unconverged);
  std::size_t marked = 0;
  for (const auto& s : report.at("scans"))
    if (s.at("outcome") == "unconverged") {
      ++marked;
      EXPECT_EQ(s.at("registration").at("unconverged"), "iteration bound");
    }
  EXPECT_EQ(marked, unconverged);
}

}  // namespace
}  // namespace esoc::test
