// Registration on the command line, run as a user would: sequences without
// poses, the street at 30 m, an elevation error, KITTI's camera truth, and
// the warnings and refusals around them.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "io/atomic_file.hpp"
#include "io/kitti_bin.hpp"
#include "io/output_set.hpp"
#include "io/pcd.hpp"
#include "io/poses.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

using Result = CliResult;
Result run(const std::string& args) { return run_cli(args); }


TEST(CliRegistration, ASequenceWithoutPosesMapsWithRegistrationAloneAndIsScored) {
  const std::string seq = simulated("noposes", 120);
  const std::string out = fs::path(seq).parent_path().string();
  fs::remove(seq + "/poses.txt");
  const Result m = run("map --engine hash --backend reference --range 5 --input " + seq + " --out " + out +
                       "/m.pcd --trajectory " + out + "/t.txt --report " + out + "/r.json");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_NE(m.output.find("no poses"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("registration: 120 scans, 119 aligned, 1 kept the prior (empty map 1)"), std::string::npos)
      << m.output;
  EXPECT_EQ(m.output.find("warning"), std::string::npos) << m.output;
  const auto report = nlohmann::json::parse(read_file(out + "/r.json"));
  EXPECT_EQ(report.at("totals").at("registration").at("scans"), 120);
  EXPECT_TRUE(report.at("scans").at(1).at("registration").contains("correction_m"));
  const Result e = run("evaluate " + out + "/m.pcd --out " + out + "/q.json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto q = nlohmann::json::parse(read_file(out + "/q.json"));
  EXPECT_LT(q.at("trajectory").at("ate_aligned_m").get<double>(), 0.02) << e.output;
  EXPECT_LT(q.at("map_quality").at("error_share").get<double>(), 0.05) << e.output;
}

// The street recordings' case on the command line: a car's scans, no pose
// file, mapped at 30 m, where the hash engine's voxels default to 0.3 m.
TEST(CliRegistration, AStreetWithoutPosesMapsAtThirtyMetresInItsOwnVoxels) {
  const std::string seq = temp_dir("street") + "/seq";
  ASSERT_EQ(run("simulate --scene street --out " + seq + " --scans 20 --seed 3 --realistic").exit_code, 0);
  fs::remove(seq + "/poses.txt");
  const std::string out = fs::path(seq).parent_path().string();
  const Result m = run("map --engine hash --backend reference --range 30 --floor -100 --input " + seq + " --out " +
                       out + "/m.pcd --report " + out + "/r.json --trajectory " + out + "/t.txt");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const auto report = nlohmann::json::parse(read_file(out + "/r.json"));
  EXPECT_DOUBLE_EQ(report.at("params").at("leaf").get<double>(), 0.3);
  EXPECT_EQ(report.at("totals").at("outcomes").at("integrated"), 19);
  const Result e = run("evaluate " + out + "/m.pcd --out " + out + "/q.json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto q = nlohmann::json::parse(read_file(out + "/q.json"));
  EXPECT_LT(q.at("trajectory").at("ate_aligned_m").get<double>(), 0.02) << e.output;
  EXPECT_EQ(run("simulate --scene moon --out " + out + "/x").exit_code, 2);
  EXPECT_EQ(run("simulate --scene street --tilt 3 --out " + out + "/x").exit_code, 2);
}

// A street simulated by a LiDAR whose beams fire 0.205 degrees above what it
// reports: mapped with the correction the map lies on the street, and the
// evaluation, taking the map's recorded correction, scores the surface the
// sensor saw once corrected; uncorrected, the map sinks below the road.
TEST(CliRegistration, AnElevationErrorIsCorrectedByTheMapAndItsEvaluation) {
  const std::string seq = temp_dir("elevation") + "/seq";
  ASSERT_EQ(run("simulate --scene street --out " + seq + " --scans 40 --seed 2 --realistic --elevation-error 0.205")
                .exit_code,
            0);
  fs::remove(seq + "/poses.txt");
  const std::string out = fs::path(seq).parent_path().string();
  std::map<std::string, nlohmann::json> scored;
  for (const std::string correction : {"0.205", "0"}) {
    const std::string m = out + "/m" + correction;
    const Result r = run("map --engine hash --backend reference --range 30 --floor -100 --elevation-correction " +
                         correction + " --input " + seq + " --out " + m + ".pcd --trajectory " + m + ".txt");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Result e = run("evaluate " + m + ".pcd --out " + m + ".json");
    ASSERT_EQ(e.exit_code, 0) << e.output;
    scored[correction] = nlohmann::json::parse(read_file(m + ".json"));
  }
  EXPECT_LT(scored["0.205"].at("map_quality").at("error_share").get<double>(), 0.05);
  EXPECT_LT(scored["0.205"].at("trajectory").at("ate_aligned_m").get<double>(), 0.02);
  EXPECT_GT(scored["0"].at("map_quality").at("error_share").get<double>(), 0.2);
  const Result bad = run("map --engine hash --elevation-correction 11 --input " + seq + " --out " + out + "/bad.pcd");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("elevation-correction"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out + "/bad.pcd"));
  const Result sim_bad = run("simulate --elevation-error -11 --out " + out + "/x");
  EXPECT_EQ(sim_bad.exit_code, 2);
  EXPECT_NE(sim_bad.output.find("elevation-error"), std::string::npos) << sim_bad.output;
}

// KITTI's truth is its camera's: given as such with its calib.txt, the
// trajectory scores as against the LiDAR's own truth; without the
// calibration the motions compare in two frames.
TEST(CliRegistration, ACamerasTruthWithItsCalibrationScoresAsTheLidarsOwn) {
  const std::string seq = simulated("calib", 20);
  const std::string out = fs::path(seq).parent_path().string();
  ASSERT_EQ(run("map --engine hash --backend reference --range 5 --input " + seq + " --out " + out +
                "/m.pcd --trajectory " + out + "/t.txt")
                .exit_code,
            0);
  // KITTI sequence 00's mounting, rounded: x forward, y left, z up into the
  // camera's z forward, x right, y down, 0.29 m behind it.
  Pose3 tr = Pose3::Identity();
  tr.linear() << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  tr.translation() = Eigen::Vector3d(-0.012, -0.054, -0.292);
  std::string calib = "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\nTr:";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) calib += " " + std::to_string(tr.matrix()(r, c));
  std::ofstream(out + "/calib.txt") << calib << "\n";
  std::vector<Pose3> camera;
  for (const PoseEntry& e : read_poses(seq + "/gt_poses.txt").poses) camera.push_back(tr * e.pose * tr.inverse());
  write_kitti_poses(out + "/camera.txt", camera);
  std::map<std::string, nlohmann::json> scored;
  for (const std::string truth : {"lidar", "calibrated", "camera"}) {
    const std::string flags = truth == "lidar" ? ""
                                               : " --gt-poses " + out + "/camera.txt" +
                                                     (truth == "calibrated" ? " --gt-calib " + out + "/calib.txt" : "");
    const Result e = run("evaluate " + out + "/m.pcd --out " + out + "/" + truth + ".json" + flags);
    ASSERT_EQ(e.exit_code, 0) << e.output;
    scored[truth] = nlohmann::json::parse(read_file(out + "/" + truth + ".json")).at("trajectory");
  }
  for (const char* field : {"ate_aligned_m", "ate_first_m"})
    EXPECT_NEAR(scored["calibrated"].at(field).get<double>(), scored["lidar"].at(field).get<double>(), 1e-6) << field;
  EXPECT_GT(scored["camera"].at("ate_first_m").get<double>(), 10 * scored["lidar"].at("ate_first_m").get<double>());
  const Result alone = run("evaluate " + out + "/m.pcd --gt-calib " + out + "/calib.txt");
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.output.find("--gt-calib goes with --gt-poses"), std::string::npos) << alone.output;
}

// Scans after the first cut to 150 points: fewer than registration needs
// find a plane, so each keeps its prior, which without poses is a guess.
TEST(CliRegistration, ScansThatKeepAGuessedPriorAreCountedAndWarnedOf) {
  const std::string seq = simulated("guessed", 10);
  const std::string out = fs::path(seq).parent_path().string();
  fs::remove(seq + "/poses.txt");
  for (int i = 1; i < 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/velodyne/%06d.bin", i);
    const std::vector<float> xyz = read_kitti_bin(seq + name);
    const std::size_t n = xyz.size() / 3, stride = n / 150;
    std::vector<float> cut;
    for (std::size_t k = 0; k < n && cut.size() < 3 * 150; k += stride) cut.insert(cut.end(), &xyz[3 * k], &xyz[3 * k + 3]);
    write_kitti_bin(seq + name, cut, 0.0f);
  }
  const Result m = run("map --engine hash --backend reference --range 5 --input " + seq + " --out " + out + "/m.pcd");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_NE(m.output.find("registration: 10 scans, 0 aligned, 10 kept the prior (empty map 1, few correspondences 9)"),
            std::string::npos)
      << m.output;
  EXPECT_NE(m.output.find("warning: 9 of 10 scans kept their prior, which with no poses is a constant-velocity guess"),
            std::string::npos)
      << m.output;
}

TEST(CliRegistration, FewerRegistrationPointsThanItNeedsIsAUsageError) {
  const std::string seq = simulated("few_points", 3);
  const Result r = run("map --engine hash --registration-points 199 --input " + seq + " --out " + seq + "/m.pcd");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("registration-points: expected from 200 to 32768 points"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(seq + "/m.pcd"));
}

// With odometry the report counts, per scan, the weakly seen tilt
// directions weighed against the odometry's; with no error allowed for
// the odometry's tilt they are held instead, and a negative one is a usage
// error that names the flag.
TEST(CliRegistration, TheReportCountsWeighedDirectionsAndATiltErrorOfZeroHoldsThem) {
  const std::string seq = simulated("weighed", 20);
  const std::string out = fs::path(seq).parent_path().string();
  std::map<std::string, std::pair<int, int>> counted;  // weighed, held over the scans
  for (const std::string tilt : {"0.1", "0"}) {
    const Result m = run("map --engine hash --backend reference --range 5 --odometry-tilt-error " + tilt +
                         " --input " + seq + " --out " + out + "/m" + tilt + ".pcd --report " + out + "/r" + tilt +
                         ".json");
    ASSERT_EQ(m.exit_code, 0) << m.output;
    const auto report = nlohmann::json::parse(read_file(out + "/r" + tilt + ".json"));
    for (const auto& scan : report.at("scans"))
      if (scan.contains("registration") && !scan.at("registration").is_null()) {
        counted[tilt].first += scan.at("registration").at("weighed_directions").get<int>();
        counted[tilt].second += scan.at("registration").at("held_directions").get<int>();
      }
  }
  EXPECT_GT(counted["0.1"].first, 0);
  EXPECT_EQ(counted["0"].first, 0);
  EXPECT_GT(counted["0"].second, counted["0.1"].second);
  const Result bad = run("map --engine hash --odometry-tilt-error -1 --input " + seq + " --out " + out + "/bad.pcd");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("odometry-tilt-error"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out + "/bad.pcd"));
}

TEST(CliRegistration, WithoutPosesOrRegistrationTheErrorSaysWhy) {
  const std::string seq = simulated("noposes_off", 10);
  const std::string out = fs::path(seq).parent_path().string();
  fs::remove(seq + "/poses.txt");
  const Result r = run("map --engine hash --registration off --input " + seq + " --out " + out + "/m.pcd");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no pose file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("registration alone"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/m.pcd"));
}

TEST(CliRegistration, ThePaperEngineHasNoRegistration) {
  const std::string seq = simulated("paper_reg", 10);
  const Result r = run("map --registration 6dof --input " + seq + " --out " + seq + "/m.pcd");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--registration is a registration parameter; --engine paper does not use it"),
            std::string::npos)
      << r.output;
}

// A trajectory alone, a peer's for instance, scored against the truth with
// the map's own trajectory scores: itself scores 0; a truth shorter than it
// is refused naming both files; a truth longer is cut to it.
TEST(CliRegistration, ATrajectoryAloneIsScoredAgainstTheTruth) {
  const std::string seq = simulated("trajectory_alone", 60);
  const std::string out = fs::path(seq).parent_path().string(), gt = seq + "/gt_poses.txt";
  const Result self = run("evaluate --trajectory " + gt + " --gt-poses " + gt + " --out " + out + "/q.json");
  ASSERT_EQ(self.exit_code, 0) << self.output;
  const auto q = nlohmann::json::parse(read_file(out + "/q.json"));
  EXPECT_LT(q.at("trajectory").at("ate_aligned_m").get<double>(), 1e-9) << self.output;
  const std::string text = read_file(gt);
  std::ofstream(out + "/short.txt") << text.substr(0, text.find('\n', text.size() / 2) + 1);
  const Result shorter = run("evaluate --trajectory " + gt + " --gt-poses " + out + "/short.txt");
  EXPECT_EQ(shorter.exit_code, 1) << shorter.output;
  EXPECT_NE(shorter.output.find("short.txt"), std::string::npos) << shorter.output;
  EXPECT_NE(shorter.output.find("gt_poses.txt"), std::string::npos) << shorter.output;
  const Result longer = run("evaluate --trajectory " + out + "/short.txt --gt-poses " + gt);
  EXPECT_EQ(longer.exit_code, 0) << longer.output;
}

}  // namespace
}  // namespace esoc::test
