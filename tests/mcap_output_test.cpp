// map --mcap (ros2/run_mcap): the run as a ROS 2 MCAP, read back through
// the project's own reader and through an independent one (the mcap
// library's ROS 2 decoder, tests/support/read_mcap.py, from
// scripts/python-tools.sh), with every topic and message count as written.
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "io/pcd.hpp"
#include "io/poses.hpp"
#include "io/text.hpp"
#include "ros2/mcap_reader.hpp"
#include "ros2/messages.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

// The run of the rosbag2 fixtures' drive with --mcap and a snapshot at every mapped scan.
struct MappedRun {
  std::string dir, mcap, map, trajectory;
};
MappedRun mapped(const std::string& name, const std::string& flags) {
  MappedRun r;
  r.dir = temp_dir(name);
  r.mcap = r.dir + "/run.mcap";
  r.map = r.dir + "/map.pcd";
  r.trajectory = r.dir + "/trajectory.txt";
  fs::create_directory(r.dir + "/snapshots");
  const CliResult c = run_cli("map --backend reference --input " + test_data("rosbag2/seq") + " --out " + r.map +
                              " --trajectory " + r.trajectory + " --mcap " + r.mcap + " --snapshot-every 1" +
                              " --snapshot-dir " + r.dir + "/snapshots " + flags);
  EXPECT_EQ(c.exit_code, 0) << c.output;
  return r;
}

TEST(McapOutput, ItsOwnReaderFindsTheMapThePosesAndEveryScan) {
  for (const char* engine : {"paper", "hash"}) {
    const MappedRun run = mapped(std::string("mcap_own_") + engine, std::string("--engine ") + engine);
    const std::size_t scans = poses_of(read_poses(run.trajectory)).size();
    const std::size_t snapshots =
        std::distance(fs::directory_iterator(run.dir + "/snapshots"), fs::directory_iterator{});
    ros2::McapReader reader(run.mcap);
    ASSERT_TRUE(reader.has_summary());
    std::map<std::string, std::size_t> counts;
    std::vector<float> last_map;
    ros2::Header h;
    ros2::PoseValues last_tf;
    for (ros2::RawMessage m; reader.next(m);) {
      const ros2::McapChannel& c = reader.channels().at(m.channel);
      ++counts[c.topic];
      if (c.topic == "/esoc_lam/map") {
        const ros2::Cloud cloud = ros2::decode_cloud(m.data, m.size, h);
        EXPECT_EQ(h.frame_id, "odom");
        decode_xyz(cloud.layout, cloud.data, cloud.size, last_map);
      }
      if (c.topic == "/tf") {
        const auto ts = ros2::decode_tf(m.data, m.size, h);
        ASSERT_EQ(ts.size(), 1u);
        EXPECT_EQ(ts[0].child_frame_id, "esoc_lidar");
        last_tf = ts[0].transform;
      }
    }
    EXPECT_EQ(counts["/esoc_lam/pose"], scans) << engine;
    EXPECT_EQ(counts["/tf"], scans);
    EXPECT_EQ(counts["/diagnostics"], scans);
    EXPECT_EQ(counts["/esoc_lam/path"], 1u);
    EXPECT_EQ(counts["/esoc_lam/map"], snapshots + 1) << engine;
    EXPECT_GT(snapshots, 0u);
    EXPECT_TRUE(same_bits(last_map, read_pcd(run.map))) << engine;  // the final map, as the PCD has it
    const Pose3 last = poses_of(read_poses(run.trajectory)).back();
    EXPECT_NEAR(last_tf.x, last.translation().x(), 1e-12);
    EXPECT_NEAR(last_tf.y, last.translation().y(), 1e-12);
    EXPECT_NEAR(last_tf.z, last.translation().z(), 1e-12);
  }
}

TEST(McapOutput, AnIndependentReaderDecodesEveryTopicAndCount) {
  const std::string python = std::string(ESOC_SOURCE_DIR) + "/.venv-tools/bin/python3";
  ASSERT_TRUE(fs::exists(python)) << python << " is missing: scripts/python-tools.sh makes it";
  const MappedRun run = mapped("mcap_independent", "--engine hash");
  const std::size_t scans = poses_of(read_poses(run.trajectory)).size();
  const std::string json = run.dir + "/topics.json";
  const std::string command =
      python + " " + ESOC_SOURCE_DIR + "/tests/support/read_mcap.py " + run.mcap + " > " + json + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_file(json);
  const nlohmann::json topics = nlohmann::json::parse(read_file(json));
  const std::size_t snapshots =
      std::distance(fs::directory_iterator(run.dir + "/snapshots"), fs::directory_iterator{});
  const nlohmann::json expected = {
      {"/diagnostics", {"diagnostic_msgs/msg/DiagnosticArray", scans}},
      {"/esoc_lam/map", {"sensor_msgs/msg/PointCloud2", snapshots + 1}},
      {"/esoc_lam/path", {"nav_msgs/msg/Path", 1}},
      {"/esoc_lam/pose", {"geometry_msgs/msg/PoseStamped", scans}},
      {"/tf", {"tf2_msgs/msg/TFMessage", scans}}};
  EXPECT_EQ(topics, expected) << topics.dump();
}

TEST(McapOutput, AFailedRunLeavesNoMcap) {
  const std::string dir = temp_dir("mcap_failed");
  // Every point beyond the range: the map is empty and nothing is written.
  const CliResult r = run_cli("map --backend reference --input " + test_data("rosbag2/seq") + " --out " + dir +
                              "/map.pcd --mcap " + dir + "/run.mcap --range 0.01");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/run.mcap"));
  EXPECT_TRUE(fs::is_empty(dir)) << "a temporary was left";
}

TEST(McapOutput, AnMcapThatWouldReplaceTheInputIsRefused) {
  const std::string dir = temp_dir("mcap_input") + "/rec";
  fs::copy(test_data("rosbag2/zstd.mcap"), dir + ".mcap");
  const CliResult r = run_cli("map --backend reference --bag " + dir + ".mcap --out " + dir + ".pcd --mcap " + dir +
                              ".mcap");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--mcap"), std::string::npos) << r.output;
  // A file inside a rosbag2 folder given as the input.
  fs::copy(test_data("rosbag2/split"), dir);
  const CliResult f = run_cli("map --backend reference --bag " + dir + " --out " + dir + ".pcd --mcap " + dir +
                              "/split_1.mcap");
  EXPECT_EQ(f.exit_code, 2) << f.output;
  EXPECT_NE(f.output.find("split_1.mcap"), std::string::npos) << f.output;
}

}  // namespace
}  // namespace esoc::test
