// Ground robots turning in place and sweeps smeared by motion, as a new
// user maps them: the hash engine's defaults, the map scored against the
// simulator's world.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/text.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

struct Quality {
  double error_share = 1, coverage_share = 0;
  std::string output;
};

Quality map_and_score(const std::string& seq, const std::string& out, const std::string& flags,
                      const std::string& score_flags = "") {
  Quality q;
  const CliResult m = run_cli("map --backend reference --engine hash " + flags + " --input " + seq + " --out " + out +
                              ".pcd");
  q.output = m.output;
  EXPECT_EQ(m.exit_code, 0) << m.output;
  const CliResult e = run_cli("evaluate " + out + ".pcd --out " + out + ".json " + score_flags);
  EXPECT_EQ(e.exit_code, 0) << e.output;
  if (m.exit_code != 0 || e.exit_code != 0) return q;
  const auto doc = nlohmann::json::parse(read_file(out + ".json"));
  q.error_share = doc.at("map_quality").at("error_share").get<double>();
  q.coverage_share = doc.at("map_quality").at("coverage_share").get<double>();
  return q;
}

// An RS-16 0.4 m up on a TurtleBot turning 270 degrees in place at 1 rad/s
// at each corner of its loop, its odometry 2 % off in distance and 3 % in
// turns (8 degrees a corner), 1 cm of range noise, at 5 m: every seed, in
// both registration modes, maps with at most 1 % of the map more than 5 cm
// off and at least 95 % of what it saw.
class TurnsInPlace : public ::testing::TestWithParam<int> {};

TEST_P(TurnsInPlace, EverySeedMapsWithinOnePercentInBothModes) {
  const std::string dir = temp_dir("turns_" + std::to_string(GetParam()));
  const CliResult s = run_cli("simulate --out " + dir + "/seq --seed " + std::to_string(GetParam()) +
                              " --turn-rate 1 --spin 180 --wheel-scale 0.02 --gyro-scale 0.03 --range-noise 0.01");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  for (const char* mode : {"6dof", "planar"}) {
    SCOPED_TRACE(mode);
    const Quality q = map_and_score(dir + "/seq", dir + "/" + mode, std::string("--range 5 --registration ") + mode);
    EXPECT_LE(q.error_share, 0.01) << q.output;
    EXPECT_GE(q.coverage_share, 0.95) << q.output;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TurnsInPlace, ::testing::Range(1, 11));

// A car at 4-10 m/s smears each 0.1 s sweep by 0.4-1 m. On the odometry's
// true poses, the smeared scans deskewed (the first one too, once the
// motion is known) map about as close to the world as instantaneous ones,
// and several times closer than the smeared ones as taken.
TEST(Sweeps, ACarsSmearedSweepsMapAsInstantaneousOnes) {
  const std::string dir = temp_dir("sweeps");
  for (const char* sweep : {"0", "0.1"}) {
    const CliResult s = run_cli(std::string("simulate --scene street --scans 30 --sweep-time ") + sweep + " --out " +
                                dir + "/seq" + sweep);
    ASSERT_EQ(s.exit_code, 0) << s.output;
  }
  const std::string flags = "--registration off";
  const Quality still = map_and_score(dir + "/seq0", dir + "/still", flags + " --deskew off");
  const Quality smeared = map_and_score(dir + "/seq0.1", dir + "/smeared", flags + " --deskew off");
  const Quality deskewed = map_and_score(dir + "/seq0.1", dir + "/deskewed", flags);
  EXPECT_NE(deskewed.output.find("deskewed: 29 scans from azimuth order"), std::string::npos) << deskewed.output;
  EXPECT_LT(deskewed.error_share, smeared.error_share / 3) << deskewed.output;
  EXPECT_LT(deskewed.error_share, still.error_share + 0.005) << deskewed.output;
  EXPECT_GT(deskewed.coverage_share, still.coverage_share - 0.02) << deskewed.output;
}

// A car at 10 m/s whose driver dropped one frame, or three: its odometry
// steps 2 m or 4 m between two scans, which is motion at the scans' times,
// not the reset a 1 m bound alone took it for (ATE 0.53 m and 1.50 m then).
// With the hash engine's defaults every drop maps as the street without one.
TEST(Sweeps, ACarsDroppedFramesAreMotionNotOdometryJumps) {
  const std::string dir = temp_dir("dropped");
  ASSERT_EQ(run_cli("simulate --scene street --out " + dir + "/seq").exit_code, 0);
  for (const int dropped : {0, 1, 3}) {
    SCOPED_TRACE(std::to_string(dropped) + " dropped");
    const std::string seq = dir + "/seq" + std::to_string(dropped);
    fs::copy(dir + "/seq", seq, fs::copy_options::recursive);
    std::istringstream times(read_file(seq + "/times.txt")), truth(read_file(seq + "/gt_poses.txt"));
    std::string kept_times, kept_truth;
    std::string t, g;
    for (int i = 0; std::getline(times, t) && std::getline(truth, g); ++i) {
      if (i >= 50 && i < 50 + dropped) {
        fs::remove(seq + "/velodyne/0000" + std::to_string(i) + ".bin");
        continue;
      }
      kept_times += t + "\n";
      kept_truth += g + "\n";
    }
    std::ofstream(seq + "/times.txt") << kept_times;
    std::ofstream(dir + "/truth" + std::to_string(dropped) + ".txt") << kept_truth;
    const CliResult m = run_cli("map --backend reference --engine hash --input " + seq + " --out " + seq +
                                ".pcd --trajectory " + seq + ".traj");
    ASSERT_EQ(m.exit_code, 0) << m.output;
    EXPECT_EQ(m.output.find("odometry jumps"), std::string::npos) << m.output;
    const CliResult e = run_cli("evaluate --trajectory " + seq + ".traj --gt-poses " + dir + "/truth" +
                                std::to_string(dropped) + ".txt --out " + seq + ".json");
    ASSERT_EQ(e.exit_code, 0) << e.output;
    const double ate = nlohmann::json::parse(read_file(seq + ".json")).at("trajectory").at("ate_aligned_m").get<double>();
    EXPECT_LT(ate, 0.02) << e.output;
  }
}

}  // namespace
}  // namespace esoc::test
