// The run record: a map's header says how it was made, `evaluate` and
// `render` reproduce the run from it, and `--trajectory` writes the pose of
// every scan.
#include <random>

#include <nlohmann/json.hpp>

#include "core/param_table.hpp"
#include "io/pcd.hpp"
#include "io/poses.hpp"
#include "io/run_record.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

std::string run(const std::string& args, int* code = nullptr) {
  const CliResult r = run_cli(args);
  if (code) *code = r.exit_code;
  return r.output;
}

TEST(RunRecord, ReadsBackWhatItWrote) {
  RunRecord r;
  r.input = "/data/seq with space";
  r.poses = "/data/seq with space/poses.txt";
  r.pose_format = "kitti";
  r.time_tolerance_s = 0.025;
  r.frame = "lidar";
  r.params = record_params(engine_defaults(Engine::Hash));
  r.outcomes = {Outcome::Init, Outcome::Skipped, Outcome::Integrated, Outcome::Revisit};
  r.trajectory = "/out/t.txt";
  r.trajectory_format = "tum";
  const auto back = parse_record(record_comments(r), "m.pcd");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->input, r.input);
  EXPECT_EQ(back->poses, r.poses);
  EXPECT_EQ(back->time_tolerance_s, 0.025);
  EXPECT_EQ(back->frame, "lidar");
  EXPECT_EQ(back->params, r.params);
  EXPECT_EQ(back->outcomes, r.outcomes);
  EXPECT_EQ(back->trajectory_format, "tum");
  EXPECT_EQ(mapped_indices(back->outcomes), (std::vector<std::size_t>{0, 2}));
}

TEST(RunRecord, ReadsBackABagAndItsTopics) {
  RunRecord r;
  r.input = "/data/run.bag";
  r.poses = "/odom";
  r.pose_format = "odometry";
  r.outcomes = {Outcome::Init};
  r.bag = true;
  r.cloud_topic = "/rslidar_points";
  r.odom_topic = "/odom";
  r.imu_topic = "/mobile_base/sensors/imu_data";
  r.lidar_mount = "0.1,0,0.4,0,0,90";
  const auto back = parse_record(record_comments(r), "m.pcd");
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->bag);
  EXPECT_EQ(back->cloud_topic, r.cloud_topic);
  EXPECT_EQ(back->odom_topic, r.odom_topic);
  EXPECT_EQ(back->imu_topic, r.imu_topic);
  EXPECT_EQ(back->lidar_mount, r.lidar_mount);
  RunRecord folder = r;
  folder.bag = false;
  EXPECT_FALSE(parse_record(record_comments(folder), "m.pcd")->bag);
}

TEST(RunRecord, OutcomesAreKeptAsCountedRunsAndReadBackInOrder) {
  OutcomeLog log;
  std::vector<Outcome> all;
  std::mt19937 rng(15);
  for (int i = 0; i < 5000; ++i) {
    const Outcome o = rng() % 4 == 0 ? Outcome::Integrated : Outcome::Skipped;
    log.add(o);
    all.push_back(o);
  }
  EXPECT_EQ(log.size(), 5000u);
  EXPECT_EQ(log.expand(), all);
  EXPECT_LT(log.text().size(), 5000u);  // shorter than a letter a scan
  EXPECT_EQ((OutcomeLog{Outcome::Init, Outcome::Skipped, Outcome::Skipped, Outcome::Skipped, Outcome::Integrated}).text(),
            "is3m");
  RunRecord r{"/s", "/s/poses.txt", "kitti", 0.05, "world", {}, log, "", "", false, "", "", "", ""};
  EXPECT_EQ(parse_record(record_comments(r), "m.pcd")->outcomes.expand(), all);
}

TEST(RunRecord, OutcomesOfALetterAScanStillRead) {  // maps made before the counts
  auto lines = record_comments(RunRecord{"/s", "/s/poses.txt", "kitti", 0.05, "world", {}, {Outcome::Init}, "", "", false, "", "", "", ""});
  for (auto& l : lines)
    if (l.rfind("esoc-lam outcomes", 0) == 0) l = "esoc-lam outcomes imsssr";
  EXPECT_EQ(parse_record(lines, "m.pcd")->outcomes.text(), "ims3r");
  for (const char* bad : {"esoc-lam outcomes s0", "esoc-lam outcomes s01", "esoc-lam outcomes s9999999999999"}) {
    for (auto& l : lines)
      if (l.rfind("esoc-lam outcomes", 0) == 0) l = bad;
    EXPECT_THROW(parse_record(lines, "m.pcd"), std::runtime_error) << bad;
  }
}

TEST(RunRecord, AMapWithoutARecordHasNone) {
  EXPECT_FALSE(parse_record({".PCD v0.7 - Point Cloud Data file format", "made by PCL"}, "m.pcd"));
}

TEST(RunRecord, ABadRecordIsAnErrorNamingTheMapAndKey) {
  auto lines = record_comments(RunRecord{"/s", "/s/poses.txt", "kitti", 0.05, "world", {}, {Outcome::Init}, "", "", false, "", "", "", ""});
  for (auto& l : lines)
    if (l.rfind("esoc-lam outcomes", 0) == 0) l = "esoc-lam outcomes imx";
  try {
    parse_record(lines, "m.pcd");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("m.pcd: header comment 'esoc-lam outcomes': expected the letters"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(record_comments(RunRecord{"/a\nb", "/p", "kitti", 0.05, "world", {}, {}, "", "", false, "", "", "", ""}),
               std::invalid_argument);
  auto unknown = record_comments(RunRecord{"/s", "/s/poses.txt", "kitti", 0.05, "world", {}, {Outcome::Init}, "", "", false, "", "", "", ""});
  unknown.push_back("esoc-lam param warp-drive 9");
  try {
    parse_record(unknown, "m.pcd");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("m.pcd: header comment 'esoc-lam param': 'warp-drive' is not a parameter"),
              std::string::npos)
        << e.what();
  }
}

class MappedRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("run");
    int code = 0;
    run("simulate --out " + dir_ + "/seq --scans 150 --seed 3", &code);
    ASSERT_EQ(code, 0);
  }
  std::string dir_;
};

TEST_F(MappedRun, TheMapsHeaderRecordsItsParametersInputAndOutcomes) {
  int code = 0;
  run("map --backend reference --engine hash --range 3 --leaf 0.2 --input " + dir_ + "/seq --out " + dir_ +
          "/m.pcd --max-scans 100",
      &code);
  ASSERT_EQ(code, 0);
  const auto record = parse_record(parse_pcd_header(read_file(dir_ + "/m.pcd"), "m.pcd").comments, "m.pcd");
  ASSERT_TRUE(record);
  EXPECT_EQ(record->input, dir_ + "/seq");
  EXPECT_EQ(record->poses, dir_ + "/seq/poses.txt");
  EXPECT_EQ(record->outcomes.size(), 100u);
  const auto has = [&](const std::string& name, const std::string& value) {
    return std::find(record->params.begin(), record->params.end(), std::make_pair(name, value)) !=
           record->params.end();
  };
  EXPECT_TRUE(has("engine", "hash"));
  EXPECT_TRUE(has("range", "3"));
  EXPECT_TRUE(has("leaf", "0.2"));
  EXPECT_TRUE(has("min-points", "3"));
  EXPECT_FALSE(has("neighbour", "0.1"));  // the hash engine does not use it
}

TEST_F(MappedRun, EvaluateWithoutFlagsUsesTheMapsRangeAndMappedScans) {
  int code = 0;
  run("map --backend reference --range 5 --max-scans 100 --input " + dir_ + "/seq --out " + dir_ +
          "/m.pcd --report " + dir_ + "/r.json",
      &code);
  ASSERT_EQ(code, 0);
  std::size_t mapped = 0;
  const auto report = nlohmann::json::parse(read_file(dir_ + "/r.json"));
  for (const auto& scan : report.at("scans")) {
    const std::string outcome = scan.at("outcome").get<std::string>();
    if (outcome == "init" || outcome == "integrated") ++mapped;
  }
  const std::string e = run("evaluate " + dir_ + "/m.pcd", &code);
  ASSERT_EQ(code, 0) << e;
  EXPECT_NE(e.find("within 5.00 m of " + std::to_string(mapped) + " mapped scans"), std::string::npos) << e;
  const std::string explicit_range = run("evaluate " + dir_ + "/m.pcd --range 2", &code);
  EXPECT_NE(explicit_range.find("within 2.00 m of " + std::to_string(mapped) + " mapped scans"), std::string::npos)
      << explicit_range;
  // A gate flag asks what that gate would have mapped, over every scan.
  const std::string gate = run("evaluate " + dir_ + "/m.pcd --gate-translation 0.5", &code);
  EXPECT_EQ(gate.find("of " + std::to_string(mapped) + " mapped scans"), std::string::npos) << gate;
}

TEST_F(MappedRun, TheTrajectoryHoldsThePoseOfEveryScanInEitherFormat) {
  int code = 0;
  run("map --backend reference --input " + dir_ + "/seq --out " + dir_ + "/m.pcd --max-scans 120 --trajectory " +
          dir_ + "/t.kitti",
      &code);
  ASSERT_EQ(code, 0);
  run("map --backend reference --input " + dir_ + "/seq --out " + dir_ + "/m.pcd --trajectory " + dir_ +
          "/t.tum --trajectory-format tum",
      &code);
  ASSERT_EQ(code, 0);
  const PoseFile odometry = read_poses(dir_ + "/seq/poses.txt");
  const PoseFile kitti = read_poses(dir_ + "/t.kitti");
  const PoseFile tum = read_poses(dir_ + "/t.tum");
  ASSERT_EQ(kitti.poses.size(), 120u);
  ASSERT_EQ(tum.poses.size(), 150u);
  EXPECT_EQ(tum.format, PoseFormat::Tum);
  const std::string times = read_file(dir_ + "/seq/times.txt");
  for (std::size_t i = 0; i < 120; ++i) {
    EXPECT_TRUE(kitti.poses[i].pose.isApprox(odometry.poses[i].pose, 1e-15)) << i;
    EXPECT_TRUE(tum.poses[i].pose.isApprox(odometry.poses[i].pose, 1e-12)) << i;
  }
  EXPECT_NEAR(tum.poses[10].time, std::stod(times.substr([&] {
                std::size_t at = 0;
                for (int l = 0; l < 10; ++l) at = times.find('\n', at) + 1;
                return at;
              }())),
              1e-9);
}

TEST_F(MappedRun, RenderTakesTheRangeFromTheMap) {
  int code = 0;
  run("map --backend reference --range 5 --input " + dir_ + "/seq --out " + dir_ + "/m.pcd", &code);
  ASSERT_EQ(code, 0);
  const std::string r = run("render " + dir_ + "/m.pcd --out " + dir_ + "/m.png --pixels 200", &code);
  EXPECT_EQ(code, 0) << r;
  EXPECT_NE(r.find("with the trajectory and scope circles"), std::string::npos) << r;
}

}  // namespace
}  // namespace esoc::test
