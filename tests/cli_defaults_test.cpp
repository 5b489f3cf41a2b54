// The first command a new user types, `esoc-lam map --engine hash --input
// SEQ` with no tuning flag, on a ground robot's, a car's and a hand-held
// sensor's recordings: the defaults follow the platform the first scan
// shows (docs/cli.md, "Defaults that follow the platform").
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "io/text.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

struct Scored {
  std::string output;
  double error_share = 1, ate_aligned_m = 1e9, rpe_10m_pct = 1e9;
};

// Maps `input` with `flags`, then scores the map and its trajectory
// (`gt`: the truth's file, empty for the sequence's own).
Scored map_and_score(const std::string& name, const std::string& input, const std::string& flags,
                     const std::string& gt = "") {
  const std::string out = temp_dir(name);
  Scored s;
  const CliResult m = run_cli("map --backend reference " + flags + " --input " + input + " --out " + out +
                              "/m.pcd --trajectory " + out + "/t.txt");
  s.output = m.output;
  EXPECT_EQ(m.exit_code, 0) << m.output;
  if (m.exit_code != 0) return s;
  const CliResult e =
      run_cli("evaluate " + out + "/m.pcd --out " + out + "/q.json" + (gt.empty() ? "" : " --gt-poses " + gt));
  s.output += e.output;
  EXPECT_EQ(e.exit_code, 0) << e.output;
  if (e.exit_code != 0) return s;
  const auto q = nlohmann::json::parse(read_file(out + "/q.json"));
  s.error_share = q.at("map_quality").at("error_share").get<double>();
  if (q.contains("trajectory")) {
    s.ate_aligned_m = q.at("trajectory").at("ate_aligned_m").get<double>();
    for (const auto& r : q.at("trajectory").at("relative"))
      if (r.at("length_m").get<double>() == 10) s.rpe_10m_pct = r.at("translation_pct").get<double>();
  }
  return s;
}

std::string simulate(const std::string& name, const std::string& flags, bool poses) {
  const std::string seq = temp_dir(name) + "/seq";
  const CliResult r = run_cli("simulate --out " + seq + " " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (!poses) fs::remove(seq + "/poses.txt");
  return seq;
}

// A TurtleBot's RS-16 0.4 m up with its drifting odometry, and from its
// scans alone: a ground robot, its floor cut 2 cm above the floor found.
TEST(CliDefaults, AGroundRobotsRecordingMapsWithoutTuningFlags) {
  for (const bool poses : {true, false}) {
    SCOPED_TRACE(poses ? "odometry" : "scans alone");
    const std::string seq = simulate(poses ? "ground_odometry" : "ground_alone", "--seed 2 --realistic", poses);
    const Scored s = map_and_score(poses ? "ground_odometry_map" : "ground_alone_map", seq, "--engine hash");
    EXPECT_NE(s.output.find("platform: ground (from the first scan"), std::string::npos) << s.output;
    EXPECT_NE(s.output.find("floor cut at -0.3"), std::string::npos) << s.output;
    EXPECT_LT(s.error_share, 0.01) << s.output;
  }
}

// A car's 64-beam LiDAR 1.73 m up, from its scans alone, with and without
// its own body in them: a car, its road kept and its body in a blind zone.
// With the paper's scope and floor cut, the hash engine's defaults before
// they followed the platform, little is left, and the run says so.
TEST(CliDefaults, ACarsScansMapWithoutTuningFlags) {
  for (const bool body : {false, true}) {
    SCOPED_TRACE(body ? "with its body" : "without its body");
    const std::string seq =
        simulate(body ? "car_body" : "car", std::string("--scene street --scans 30 --realistic") + (body ? " --body" : ""),
                 false);
    const Scored s = map_and_score(body ? "car_body_map" : "car_map", seq, "--engine hash");
    EXPECT_NE(s.output.find("platform: car (from the first scan"), std::string::npos) << s.output;
    EXPECT_NE(s.output.find("no floor cut"), std::string::npos) << s.output;
    EXPECT_LT(s.ate_aligned_m, 0.02) << s.output;
    EXPECT_LT(s.error_share, 0.01) << s.output;
  }
  const std::string seq = simulate("car_paper_scope", "--scene street --scans 3", false);
  const CliResult r = run_cli("map --engine hash --range 2 --floor -0.38 --input " + seq + " --out " +
                              temp_dir("car_paper_map") + "/m.pcd");
  EXPECT_NE(r.output.find("warning: --range 2 dropped"), std::string::npos) << r.output;
}

// MulRan's OS1-64 keyframes from its scans alone, scored against
// SC-A-LOAM's optimized poses: within the 0.029 m ATE the issue that asked
// for these defaults measured for KISS-ICP (bench/PEERS.md runs KISS-ICP
// itself: 0.012 m here).
TEST(CliDefaults, ARealCarsKeyframesMapFromTheirScansAlone) {
  const std::string data = test_data("mulran_seosan01");
  const Scored s = map_and_score("mulran", data, "--engine hash", data + "/gt_poses.txt");
  EXPECT_NE(s.output.find("platform: car (from the first scan"), std::string::npos) << s.output;
  EXPECT_LT(s.ate_aligned_m, 0.029) << s.output;
}

// BALM's hand-held walk with its poses: registration keeps them.
TEST(CliDefaults, AHandHeldWalkMapsWithoutTuningFlags) {
  const std::string data = test_data("balm_indoor_15m");
  const Scored s = map_and_score("balm", data, "--engine hash", data + "/alidarPose.csv");
  EXPECT_NE(s.output.find("no floor cut"), std::string::npos) << s.output;
  EXPECT_LT(s.ate_aligned_m, 0.02) << s.output;
}

}  // namespace
}  // namespace esoc::test
