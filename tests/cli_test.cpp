// The esoc-lam command line, run as a user would: outputs on success; on bad
// input a message naming the file and line, a non-zero exit, and no output.
#include <fcntl.h>
#include <sys/file.h>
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
#include <sstream>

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


TEST(Cli, MapWritesTheSameMapOnBothBackendsAndAReport) {
  const std::string seq = simulated("sim", 90);
  const std::string out = fs::path(seq).parent_path().string();
  const Result ref = run("map --input " + seq + " --out " + out + "/ref.pcd --backend reference --report " + out +
                         "/ref.json");
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const Result cl = run("map --input " + seq + " --out " + out + "/cl.pcd --report " + out + "/cl.json");
  ASSERT_EQ(cl.exit_code, 0) << cl.output;
  EXPECT_EQ(read_file(out + "/ref.pcd"), read_file(out + "/cl.pcd"));
  EXPECT_NE(cl.output.find("latency integrated"), std::string::npos) << cl.output;
  EXPECT_NE(cl.output.find("map: "), std::string::npos);
  const auto report = nlohmann::json::parse(read_file(out + "/cl.json"));
  std::set<std::string> outcomes, stages;
  for (const auto& scan : report.at("scans")) {
    outcomes.insert(scan.at("outcome").get<std::string>());
    for (const auto& [stage, ms] : scan.at("device_ms").items()) stages.insert(stage);
  }
  EXPECT_EQ(outcomes, (std::set<std::string>{"init", "integrated", "skipped"}));
  for (const char* stage : {"scope_limit", "voxel_filter_q4", "map_update", "map_transform"})
    EXPECT_TRUE(stages.count(stage)) << stage;
  EXPECT_EQ(report.at("totals").at("scans"), 90);
  EXPECT_TRUE(report.at("totals").at("drops").contains("quadrant_capacity"));
  EXPECT_TRUE(report.at("latency").at("integrated").contains("p95_ms"));
}

TEST(Cli, LidarFrameMapDiffersFromWorldFrameMap) {
  const std::string seq = simulated("sim", 40);
  const std::string out = fs::path(seq).parent_path().string();
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + out + "/w.pcd").exit_code, 0);
  ASSERT_EQ(run("map --backend reference --frame lidar --input " + seq + " --out " + out + "/l.pcd").exit_code, 0);
  EXPECT_EQ(fs::file_size(out + "/w.pcd"), fs::file_size(out + "/l.pcd"));
  EXPECT_NE(read_file(out + "/w.pcd"), read_file(out + "/l.pcd"));
}

TEST(Cli, SimulateIsDeterministicForASeed) {
  const std::string a = temp_dir("a") + "/seq", b = temp_dir("b") + "/seq";
  ASSERT_EQ(run("simulate --out " + a + " --scans 3 --seed 9 --range-noise 0.02").exit_code, 0);
  ASSERT_EQ(run("simulate --out " + b + " --scans 3 --seed 9 --range-noise 0.02").exit_code, 0);
  EXPECT_EQ(read_file(a + "/velodyne/000002.bin"), read_file(b + "/velodyne/000002.bin"));
  EXPECT_EQ(read_file(a + "/poses.txt"), read_file(b + "/poses.txt"));
  EXPECT_EQ(fs::file_size(a + "/velodyne/000000.bin") % 16, 0u);
}

// The convoy's lead car is 8 m ahead in every scan's LiDAR frame (in an
// instantaneous sweep: traffic stands still within one); the world file,
// what a map is scored against, is the street that stands still.
TEST(Cli, SimulatedTrafficIsInTheScansButNotInTheWorldFile) {
  const std::string dir = temp_dir("traffic");
  ASSERT_EQ(run("simulate --scene street --scans 5 --seed 1 --sweep-time 0 --out " + dir + "/still").exit_code, 0);
  ASSERT_EQ(run("simulate --scene street --scans 5 --seed 1 --sweep-time 0 --traffic --out " + dir + "/moving").exit_code,
            0);
  EXPECT_EQ(read_file(dir + "/still/world.txt"), read_file(dir + "/moving/world.txt"));
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/velodyne/%06d.bin", i);
    std::size_t ahead[2] = {0, 0};  // on the lead car's back (above the road), without and with traffic
    for (int t = 0; t < 2; ++t) {
      const std::vector<float> xyz = read_kitti_bin(dir + (t ? "/moving" : "/still") + name);
      for (std::size_t k = 0; k < xyz.size(); k += 3)
        ahead[t] +=
            xyz[k] > 7.9 && xyz[k] < 8.1 && std::fabs(xyz[k + 1]) < 0.9 && xyz[k + 2] > -1.6 && xyz[k + 2] < -0.3;
    }
    EXPECT_EQ(ahead[0], 0u) << name;
    EXPECT_GT(ahead[1], 500u) << name;
  }
  // From the scans alone the second scan's pose is the other start's, not
  // the convoy's "no motion", and the report and summary say so.
  fs::remove(dir + "/moving/poses.txt");
  const Result m = run("map --engine hash --backend reference --range 30 --floor -100 --deskew off --input " + dir +
                       "/moving --out " + dir + "/m.pcd --report " + dir + "/r.json");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_NE(m.output.find("from another start 1"), std::string::npos) << m.output;
  const auto report = nlohmann::json::parse(read_file(dir + "/r.json"));
  EXPECT_EQ(report.at("totals").at("registration").at("other_starts"), 1);
  EXPECT_TRUE(report.at("scans").at(1).at("registration").at("other_start").get<bool>());
  const Result room = run("simulate --traffic --out " + dir + "/room");
  EXPECT_EQ(room.exit_code, 2);
  EXPECT_NE(room.output.find("--traffic"), std::string::npos) << room.output;
}

TEST(Cli, SimulateRefusesToReplaceADirectoryItDidNotWrite) {
  const std::string dir = temp_dir("mine");
  std::ofstream(dir + "/precious.txt") << "keep";
  const Result r = run("simulate --out " + dir + " --scans 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("not replacing it"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/precious.txt"));
}

TEST(Cli, SimulateRefusesToReplaceASimulatedFolderHoldingFilesItDidNotWrite) {
  const std::string seq = simulated("sim", 2);
  for (const std::string& other : {seq + "/map.pcd", seq + "/velodyne/notes.txt"}) {
    std::ofstream(other) << "keep";
    const Result r = run("simulate --out " + seq + " --scans 2");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(other + ": not a file esoc-lam simulate writes"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(other));
    fs::remove(other);
  }
  const Result again = run("simulate --out " + seq + " --scans 3");  // its own files alone: replaced
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::exists(seq + "/velodyne/000002.bin"));
}

TEST(Cli, AnInputPathWithALineBreakIsRefusedBeforeAnyWork) {
  const std::string seq = simulated("sim", 3);
  const std::string broken = seq + "\nx";
  fs::rename(seq, broken);
  const Result r = run("map --backend reference --input '" + broken + "' --out " + seq + ".pcd");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a path with a line break cannot be recorded"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("scans:"), std::string::npos) << "refused after the run: " << r.output;
}

TEST(Cli, APcdHeaderErrorEchoesNoRawBytes) {
  const std::string dir = temp_dir("pcd");
  std::ofstream(dir + "/bad.pcd", std::ios::binary) << "VERSION 0.7\nBLAH \x1b[31m\x01\xff\n";
  const Result r = run("render " + dir + "/bad.pcd --out " + dir + "/b.png");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.pcd:2: unexpected header line 'BLAH \\x1b[31m\\x01\\xff'"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find_first_of("\x1b\x01\xff"), std::string::npos) << r.output;
}

TEST(Cli, AScanOfTheOtherFormatInAScanFolderIsAnErrorNotAGap) {
  const std::string seq = simulated("sim", 3);
  fs::rename(seq + "/velodyne/000001.bin", seq + "/velodyne/000001.pcd");
  const Result r = run("map --backend reference --input " + seq + " --out " + seq + "/../m.pcd");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("000001.pcd: a .pcd scan among the .bin scans of"), std::string::npos) << r.output;
}

TEST(Cli, AnUnwritableHomeStillFindsPoclsDevice) {
  const std::string seq = simulated("sim", 3);
  // A home that no one can make a cache folder in, root included: a file.
  const Result r = run_cli("map --backend opencl --input " + seq + " --out " + seq + "/../m.pcd", "env -u XDG_CACHE_HOME -u POCL_CACHE_DIR HOME=" + seq + "/poses.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot be written; PoCL's kernel cache is in"), std::string::npos) << r.output;
}

// The paper engine maps each scan at its pose as given, and says where the
// poses step further and faster than the platform can move: a pose line
// 9,999 m off is the steps into scan 10 and out of it.
TEST(Cli, APaperRunFlagsOdometryStepsBeyondThePlatform) {
  const std::string seq = simulated("sim", 20);
  const std::string dir = fs::path(seq).parent_path().string();
  const Result clean = run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd");
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_EQ(clean.output.find("odometry step"), std::string::npos) << clean.output;
  std::istringstream in(read_file(seq + "/poses.txt"));
  std::string poses;
  int i = 0;
  for (std::string line; std::getline(in, line); ++i) {
    if (i == 10) {  // the x translation, the fourth field, 9,999 m off
      std::istringstream fields(line);
      std::vector<double> v(12);
      for (double& f : v) fields >> f;
      v[3] += 9999;
      line.clear();
      for (const double f : v) line += std::to_string(f) + " ";
    }
    poses += line + "\n";
  }
  std::ofstream(seq + "/poses.txt") << poses;
  const Result r = run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd --report " + dir + "/r.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: 2 odometry steps longer than 1 m and faster than 3 m/s, at scans 10, 11"),
            std::string::npos)
      << r.output;
  const auto report = nlohmann::json::parse(read_file(dir + "/r.json"));
  EXPECT_EQ(report["totals"]["implausible_steps"], 2);
  for (const auto& scan : report["scans"])
    EXPECT_EQ(scan["implausible_step"].get<bool>(), scan["index"] == 10 || scan["index"] == 11) << scan["index"];
}

// Bad inputs: the message names the file (and line), the exit is non-zero and
// no map is left behind.
void expect_clean_failure(const std::string& seq, const std::string& message, const std::string& extra = "") {
  const std::string out = fs::path(seq).parent_path().string() + "/map.pcd";
  for (const char* backend : {"reference", "opencl"}) {
    SCOPED_TRACE(backend);
    const Result r = run(std::string("map --backend ") + backend + " --input " + seq + " --out " + out +
                         " --report " + out + ".json " + extra);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".json"));
  }
}

TEST(Cli, TruncatedScanFailsNamingTheFile) {
  const std::string seq = simulated("sim", 30);
  fs::resize_file(seq + "/velodyne/000020.bin", 1001);
  expect_clean_failure(seq, seq + "/velodyne/000020.bin: 1001 bytes is not a whole number of 16-byte points");
}

TEST(Cli, FewerPosesThanScansFailsNamingTheScanAndPoseFile) {
  const std::string seq = simulated("sim", 12);
  std::string poses = read_file(seq + "/poses.txt");
  poses.resize(poses.rfind('\n', poses.size() - 2) + 1);  // drop the last line
  std::ofstream(seq + "/poses.txt", std::ios::trunc) << poses;
  expect_clean_failure(seq, "000011.bin: needs pose 11 but " + seq + "/poses.txt has only 11 poses");
}

TEST(Cli, NonNumericPoseFailsNamingLineAndField) {
  const std::string seq = simulated("sim", 5);
  std::ofstream(seq + "/poses.txt", std::ios::app) << "1 0 0 abc 0 1 0 0 0 0 1 0\n";
  expect_clean_failure(seq, seq + "/poses.txt:6: field 4: 'abc' is not a finite number");
}

TEST(Cli, BadPcdHeaderFailsNamingFileAndLine) {
  const std::string dir = temp_dir("pcd") + "/seq";
  fs::create_directories(dir + "/scans");
  std::ofstream(dir + "/scans/000000.pcd") << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n";
  std::ofstream(dir + "/scans/000001.pcd") << "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n";
  std::ofstream(dir + "/poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n";
  expect_clean_failure(dir, dir + "/scans/000001.pcd:5: FIELDS, SIZE and TYPE must list the same number of fields");
}

TEST(Cli, MissingInputFailsNamingIt) {
  const std::string dir = temp_dir("missing");
  expect_clean_failure(dir + "/nothing-here", dir + "/nothing-here: not a directory");
}

TEST(Cli, EmptyMapIsAnErrorNotASilentOutput) {
  const std::string seq = simulated("sim", 3);
  expect_clean_failure(seq, "the map is empty: every point was dropped", "--range 0.05");
  expect_clean_failure(seq, "--range 0.05 dropped", "--range 0.05");  // and says which flag did it
}

// A car's scans with the paper's defaults (a TurtleBot's 2 m scope and a
// floor cut 0.38 m below the sensor) map into a few hundred points; with a
// 30 m range that floor cut takes the road. Each run says which flag
// dropped most of its points, on stderr, and still exits 0; with the road
// kept, or the hash engine's defaults for the car it finds, nothing is said.
TEST(Cli, ARunWhoseRangeOrFloorDropsNearlyEveryPointSaysSoNamingTheFlag) {
  const std::string dir = temp_dir("starving");
  ASSERT_EQ(run("simulate --out " + dir + "/seq --scene street --scans 3").exit_code, 0);
  const std::string map = "map --input " + dir + "/seq --out " + dir + "/map.pcd ";
  const Result paper = run(map);
  EXPECT_EQ(paper.exit_code, 0) << paper.output;
  EXPECT_NE(paper.output.find("warning: --range 2 dropped"), std::string::npos) << paper.output;
  const Result road = run(map + "--engine hash --range 30 --floor -0.38");
  EXPECT_EQ(road.exit_code, 0) << road.output;
  EXPECT_EQ(road.output.find("warning: --range"), std::string::npos) << road.output;
  EXPECT_NE(road.output.find("warning: --floor -0.38 cut"), std::string::npos) << road.output;
  for (const char* keeps : {"--engine hash --range 30 --floor -100", "--engine hash"}) {
    const Result kept = run(map + keeps);
    EXPECT_EQ(kept.exit_code, 0) << kept.output;
    EXPECT_EQ(kept.output.find("warning"), std::string::npos) << keeps << "\n" << kept.output;
  }
}

TEST(Cli, ScanOverTheRawCapacityIsAnErrorNamingTheFile) {
  const std::string seq = simulated("sim", 3);
  expect_clean_failure(seq, "000000.bin: 28800 points exceed the raw capacity of 1000", "--raw-capacity 1000");
}

TEST(Cli, ScanOverTheRawCapacityIsAnErrorEvenWhereTheGateSkipsIt) {
  const std::string seq = simulated("sim", 3);  // scans 1 and 2 are skipped: 2.5 cm apart
  const std::string bin = seq + "/velodyne/000001.bin";
  const std::string twice = read_file(bin) + read_file(bin);
  std::ofstream(bin, std::ios::binary) << twice;
  const std::size_t points = read_file(seq + "/velodyne/000000.bin").size() / 16;
  expect_clean_failure(seq, "000001.bin: " + std::to_string(2 * points) + " points exceed the raw capacity", "--raw-capacity " + std::to_string(points + 1));
}

TEST(Cli, APoseBeyondAnyPlaceIsAnErrorNamingTheLineAndField) {
  const std::string seq = simulated("sim", 12);
  std::string poses = read_file(seq + "/poses.txt");
  std::size_t line6 = 0;
  for (int i = 0; i < 5; ++i) line6 = poses.find('\n', line6) + 1;
  const std::size_t f4 = [&] {
    std::size_t at = line6;
    for (int i = 0; i < 3; ++i) at = poses.find(' ', at) + 1;
    return at;
  }();
  poses.replace(f4, poses.find(' ', f4) - f4, "1e300");
  std::ofstream(seq + "/poses.txt") << poses;
  expect_clean_failure(seq, seq + "/poses.txt:6: field 4: translation");
}

TEST(Cli, MissingOutputDirectoryFailsBeforeMapping) {
  const std::string seq = simulated("sim", 3);
  const Result r = run("map --backend reference --input " + seq + " --out " + seq + "/no/such/dir/map.pcd");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/no/such/dir does not exist"), std::string::npos) << r.output;
  const Result q = run("map --backend reference --input " + seq + " --out " + seq + "/m.pcd --report " + seq +
                       "/nope/r.json");
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_FALSE(fs::exists(seq + "/m.pcd"));
}

TEST(Cli, AnOutputThatIsAnInputOrAnotherOutputIsRefusedBeforeAnyWork) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  const std::string scan = seq + "/velodyne/000002.bin", poses = seq + "/poses.txt";
  const std::string scan_bytes = read_file(scan), pose_bytes = read_file(poses);
  fs::create_directory(dir + "/adir");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--out " + scan, "--out " + scan + ": is the input"},
      {"--out " + seq + "/velodyne/../velodyne/000002.bin", "refusing to overwrite an input"},
      {"--out " + poses, "--out " + poses + ": is the input"},
      {"--out " + dir + "/m.pcd --trajectory " + poses, "--trajectory " + poses + ": is the input"},
      {"--out " + dir + "/x.pcd --report " + dir + "/x.pcd", "--report " + dir + "/x.pcd: is also --out"},
      {"--out " + dir + "/adir", "--out " + dir + "/adir: is a directory"},
      {"--out /proc/esoc-map.pcd", "--out /proc/esoc-map.pcd: cannot create a file in /proc"},
      {"--out " + dir + "/s.pcd --snapshot-every 1 --snapshot-dir " + seq + "/velodyne",
       "holds the input " + seq + "/velodyne/000000.bin"},
  };
  for (const auto& [flags, expect] : cases) {
    const Result r = run("map --backend reference --input " + seq + " " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << flags << ": " << r.output;
  }
  EXPECT_EQ(read_file(scan), scan_bytes);
  EXPECT_EQ(read_file(poses), pose_bytes);
  EXPECT_FALSE(fs::exists(dir + "/x.pcd"));
  EXPECT_FALSE(fs::exists(dir + "/m.pcd"));
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  const Result e = run("evaluate " + dir + "/m.pcd --out " + dir + "/m.pcd");
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_NE(e.output.find("is the input " + dir + "/m.pcd"), std::string::npos) << e.output;
  const Result g = run("render " + dir + "/m.pcd --out " + dir + "/m.pcd");
  EXPECT_EQ(g.exit_code, 2) << g.output;
}

TEST(Cli, StaleTemporariesOfKilledRunsAreSweptAndALiveRunsKept) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  const std::string stale = dir + "/.m.pcd.esoc-tmp." + std::to_string(::getpid()) + ".999";  // held by no one
  std::ofstream(stale) << "half a map";
  const Temporary live(dir + "/m.pcd");  // this process's, held while it runs
  ASSERT_EQ(::write(live.fd(), "a map", 5), 5);
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live.path()));
  for (const auto& e : fs::directory_iterator(dir))  // the run left none of its own
    EXPECT_TRUE(e.path() == live.path() || !is_temporary_name(e.path().filename().string())) << e.path();
}

// Two containers on one volume: a run's PID means nothing in the other's
// namespace. A temporary whose PID names no process here but that a live
// run holds stays.
TEST(Cli, ATemporaryHeldByALiveRunIsKeptWhateverPidItsNameCarries) {
  const std::string seq = simulated("sim", 5);
  const std::string dir = fs::path(seq).parent_path().string();
  const pid_t gone = ::fork();  // a PID no process here has
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string held = dir + "/.m.pcd.esoc-tmp." + std::to_string(gone) + ".0";
  const int fd = ::open(held.c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  EXPECT_TRUE(fs::exists(held));
  ::close(fd);  // its run is gone now: the next run sweeps it
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  EXPECT_FALSE(fs::exists(held));
}

TEST(Cli, EvaluateScoresAMapAndWritesJson) {
  const std::string seq = simulated("sim", 120);
  const std::string dir = fs::path(seq).parent_path().string();
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  const Result r = run("evaluate " + dir + "/m.pcd --input " + seq + " --out " + dir + "/q.json --row clean");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("against " + seq + "/world.txt (ground-truth poses"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| clean | 0.00 % |"), std::string::npos) << r.output;
  const std::string json = read_file(dir + "/q.json");
  const auto q = nlohmann::json::parse(json);
  EXPECT_GT(q.at("map_quality").at("points").get<int>(), 0) << json;
  EXPECT_EQ(q.at("map_quality").at("error_share").get<double>(), 0.0) << json;
  EXPECT_TRUE(q.at("baseline_quality").contains("coverage_share")) << json;
}

TEST(Cli, EvaluateRejectsAnEmptyMap) {
  const std::string seq = simulated("sim", 3);
  const std::string dir = fs::path(seq).parent_path().string();
  std::ofstream(dir + "/empty.pcd") << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 0\nDATA ascii\n";
  const Result r = run("evaluate " + dir + "/empty.pcd --input " + seq + " --out " + dir + "/q.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("the map is empty"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/q.json"));
}

TEST(Cli, RenderDrawsAPng) {
  const std::string seq = simulated("sim", 60);
  const std::string dir = fs::path(seq).parent_path().string();
  ASSERT_EQ(run("map --backend reference --input " + seq + " --out " + dir + "/m.pcd").exit_code, 0);
  const Result r = run("render " + dir + "/m.pcd --out " + dir + "/m.png --input " + seq + " --pixels 300");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string png = read_file(dir + "/m.png");
  ASSERT_GT(png.size(), 100u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(r.output.find("300x"), std::string::npos) << r.output;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("map --input x --out y --frobnicate 3").exit_code, 2);
  EXPECT_NE(run("map --input x --out y --frobnicate 3").output.find("unknown option --frobnicate"), std::string::npos);
  EXPECT_EQ(run("map --input x").exit_code, 2);
  EXPECT_EQ(run("map --input x --out y --range -1").exit_code, 2);
  EXPECT_EQ(run("map --input x --out y --voxel-capacity lots").exit_code, 2);
  EXPECT_EQ(run("teleport").exit_code, 2);
  EXPECT_EQ(run("map --input x --out y --time-tolerance -1").exit_code, 2);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST(Cli, StrayArgumentsAndShortOptionsAreUsageErrors) {
  const Result stray = run("map --input x --out y extra");
  EXPECT_EQ(stray.exit_code, 2);
  EXPECT_NE(stray.output.find("unexpected argument 'extra'"), std::string::npos) << stray.output;
  const Result shortopt = run("map --input x --out y -r 3");
  EXPECT_EQ(shortopt.exit_code, 2);
  EXPECT_NE(shortopt.output.find("unknown option -r"), std::string::npos) << shortopt.output;
  EXPECT_EQ(run("evaluate a.pcd b.pcd --input x").exit_code, 2);
  EXPECT_EQ(run("simulate --out x 7").exit_code, 2);
}

TEST(Cli, UnknownDeviceListsTheDevicesPresent) {
  const std::string seq = simulated("sim", 2);
  const Result r = run("map --input " + seq + " --out /tmp/never.pcd --device no-such-fpga");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("no OpenCL device matches --device 'no-such-fpga'; devices present:"), std::string::npos)
      << r.output;
  const Result d = run("devices");
  EXPECT_EQ(d.exit_code, 0);
  EXPECT_NE(d.output.find("Portable Computing Language"), std::string::npos) << d.output;
}

TEST(Cli, SnapshotsAreWrittenEveryNMappedScans) {
  const std::string seq = simulated("sim", 60);
  const std::string snaps = fs::path(seq).parent_path().string() + "/snaps";
  fs::create_directories(snaps);
  const Result r = run("map --backend reference --input " + seq + " --out " + snaps + "/../m.pcd --snapshot-every 5 "
                       "--snapshot-dir " + snaps);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GE(std::distance(fs::directory_iterator(snaps), fs::directory_iterator{}), 2);
}

}  // namespace
}  // namespace esoc::test

namespace esoc::test {
namespace {

}  // namespace
}  // namespace esoc::test
