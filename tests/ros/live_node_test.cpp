// esoc_lam_node live: a master on 127.0.0.1 (a free port), the node and
// rosbag play of a test bag, all started and stopped by the test. The map
// the node publishes is the offline map of the same bag; malformed
// messages are counted and skipped while the node keeps mapping.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <regex>
#include <thread>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>

#include "ros/bag_source.hpp"
#include "bag_writer.hpp"
#include "io/pcd.hpp"
#include "ros/ros_messages.hpp"
#include "ros_processes.hpp"
#include "ros/serialized_message.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

// What the test hears from the node.
struct Heard {
  std::mutex mutex;
  std::vector<float> map;
  std::size_t maps = 0;
  std::map<std::string, std::string> diagnostics;
};

// One master per test binary (ros::init is once per process).
class Live : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(scratch_root() + "/live");
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    uri_ = new std::string("http://127.0.0.1:" + std::to_string(free_port()));
    const std::string& uri = *uri_;
    env_ = new std::vector<std::string>{"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1", "ROS_HOME=" + *dir_,
                                        "ROS_LOG_DIR=" + *dir_ + "/log"};
    master_ = new Process({"rosmaster", "--core", "-p", uri.substr(uri.rfind(':') + 1)}, *env_, *dir_ + "/master.log");
    ros::M_string remap = {{"__master", uri}, {"__ip", "127.0.0.1"}};
    ros::init(remap, "esoc_lam_live_test", ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!ros::master::check() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(ros::master::check()) << "no master answered at " << uri << " within 30 s";
    spinner_ = new ros::AsyncSpinner(1);
    spinner_->start();
  }
  // Stops the master and starts a new one at the same address.
  static void restart_master() {
    delete master_;
    master_ = new Process({"rosmaster", "--core", "-p", uri_->substr(uri_->rfind(':') + 1)}, *env_,
                          *dir_ + "/master-again.log");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!ros::master::check() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_TRUE(ros::master::check()) << "the master did not come back within 30 s: " << read_log(master_->log());
  }

  // Plays `bag` to the running node and waits until it has processed `expected` scans in all.
  void play_more(const std::string& name, const std::string& bag, std::size_t expected) {
    Process play({"rosbag", "play", "--wait-for-subscribers", "-q", bag}, *env_, *dir_ + "/" + name + ".play.log");
    ASSERT_EQ(play.wait(120), 0) << "rosbag play: " << read_log(play.log());
    wait_for("scans_processed", std::to_string(expected), 20);
  }

  // Waits up to `seconds` for the node's diagnostics to say `key` is `value`.
  void wait_for(const std::string& key, const std::string& value, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end && heard(key) != value)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    EXPECT_EQ(heard(key), value) << key << "\n" << read_log(node_->log());
  }

  static void TearDownTestSuite() {
    delete spinner_;
    ros::shutdown();
    delete master_;  // stops it
  }

  // Starts the node with `params` ("_name:=value"), listens to it, plays
  // `bag`, and waits until it has processed `expected` scans.
  void run_live(const std::string& name, const std::string& bag, const std::vector<std::string>& params,
                std::size_t expected) {
    ros::NodeHandle nh;
    maps_ = nh.subscribe<sensor_msgs::PointCloud2>("/esoc_lam/map", 2, [this](const auto& m) {
      std::vector<float> xyz;
      ros1::decode_cloud(*m, xyz);
      std::lock_guard<std::mutex> lock(heard_.mutex);
      heard_.map = std::move(xyz);
      ++heard_.maps;
    });
    diagnostics_ = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 50, [this](const auto& a) {
      std::lock_guard<std::mutex> lock(heard_.mutex);
      for (const auto& s : a->status)
        if (s.name == "esoc_lam: mapping")
          for (const auto& kv : s.values) heard_.diagnostics[kv.key] = kv.value;
    });
    std::vector<std::string> argv = {ESOC_NODE, "__name:=esoc_lam"};
    argv.insert(argv.end(), params.begin(), params.end());
    node_ = std::make_unique<Process>(argv, *env_, *dir_ + "/" + name + ".node.log");
    ASSERT_TRUE(ros::service::waitForService("/esoc_lam/publish_map", ros::Duration(30)))
        << "the node did not come up: " << read_log(node_->log());
    play_more(name, bag, expected);
    EXPECT_TRUE(node_->running()) << read_log(node_->log());
  }

  // The map after asking the node for it (~publish_map), within 20 s.
  std::vector<float> requested_map() {
    std::size_t before;
    {
      std::lock_guard<std::mutex> lock(heard_.mutex);
      before = heard_.maps;
    }
    auto call = std::async(std::launch::async, [] {
      std_srvs::Trigger t;
      return ros::service::call("/esoc_lam/publish_map", t) && t.response.success;
    });
    if (call.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
      node_->stop();  // ends the call
      ADD_FAILURE() << "~publish_map did not answer within 20 s";
    }
    EXPECT_TRUE(call.get());
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(heard_.mutex);
        if (heard_.maps > before || std::chrono::steady_clock::now() > end) return heard_.map;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  std::string heard(const std::string& key) {
    std::lock_guard<std::mutex> lock(heard_.mutex);
    const auto v = heard_.diagnostics.find(key);
    return v == heard_.diagnostics.end() ? "" : v->second;
  }

  static std::string read_log(const std::string& path, std::size_t tail = 4000) {
    std::string s;
    if (FILE* f = std::fopen(path.c_str(), "r")) {
      char b[4096];
      for (std::size_t n; (n = std::fread(b, 1, sizeof(b), f)) > 0;) s.append(b, n);
      std::fclose(f);
    }
    return s.size() > tail ? s.substr(s.size() - tail) : s;
  }

  static std::string bag_of(const std::string& name, std::size_t scans, const BagWriting& w,
                            const std::function<void(std::vector<BagScan>&)>& edit = {}) {
    const std::string seq = *dir_ + "/" + name + ".seq", bag = *dir_ + "/" + name + ".bag";
    const CliResult r = run_cli("simulate --out " + seq + " --scans " + std::to_string(scans) + " --seed 5");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::vector<BagScan> s = scans_of_folder(seq, 1000);
    if (edit) edit(s);
    write_bag(bag, s, w);
    return bag;
  }

  static std::string* dir_;
  static std::string* uri_;
  static std::vector<std::string>* env_;
  static Process* master_;
  static ros::AsyncSpinner* spinner_;
  Heard heard_;
  ros::Subscriber maps_, diagnostics_;
  std::unique_ptr<Process> node_;
};

std::string* Live::dir_ = nullptr;
std::string* Live::uri_ = nullptr;
std::vector<std::string>* Live::env_ = nullptr;
Process* Live::master_ = nullptr;
ros::AsyncSpinner* Live::spinner_ = nullptr;

TEST_F(Live, TheNodesMapIsTheOfflineMapOfTheSameBag) {
  BagWriting w;  // odometry at 27 Hz beside 10 Hz clouds, the mount in /tf_static
  w.odom_rate_hz = 27;
  w.odom_offset_s = 0.013;
  w.float64 = true;
  w.mount.translation() = Eigen::Vector3d(0.1, 0, 0.3);
  const std::string bag = bag_of("same", 120, w);
  for (const char* engine : {"paper", "hash"}) {
    const std::string offline = *dir_ + "/offline-" + engine + ".pcd";
    const CliResult r =
        run_cli("map --bag " + bag + " --backend reference --engine " + engine + " --out " + offline);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    run_live(std::string("same-") + engine, bag,
             {"_backend:=reference", std::string("_engine:=") + engine, "_publish_every:=1000"}, 120);
    const std::vector<float> live = requested_map();
    EXPECT_TRUE(same_bits(live, read_pcd(offline))) << engine;
    EXPECT_EQ(heard("dropped_queue_full"), "0");
    EXPECT_EQ(heard("skipped_no_odometry"), "0");
    std::printf("[ live %s ] latency per scan, subscription to publication: p50 %s ms, p95 %s ms (of which the "
                "pipeline: p50 %s ms, p95 %s ms); drops: queue %s, no odometry %s\n",
                engine, heard("latency_p50_ms").c_str(), heard("latency_p95_ms").c_str(),
                heard("pipeline_p50_ms").c_str(), heard("pipeline_p95_ms").c_str(),
                heard("dropped_queue_full").c_str(), heard("skipped_no_odometry").c_str());
    node_->stop();
    EXPECT_EQ(node_->wait(0), 0) << read_log(node_->log());  // a clean exit on SIGINT
  }
}

TEST_F(Live, MalformedMessagesAreCountedAndSkippedAndTheNodeKeepsMapping) {
  BagWriting w;
  w.edit_cloud = [](std::size_t i, sensor_msgs::PointCloud2& c) {
    if (i == 5) c.data.resize(c.data.size() / 2);                        // shorter than width x point_step
    if (i == 9) c.fields[1].name = "u";                                   // no x
    if (i == 14) c.fields[3].datatype = sensor_msgs::PointField::UINT16;  // a half-float z
    if (i == 20) c.header.stamp.fromSec(c.header.stamp.toSec() - 0.5);    // backwards
  };
  // And an odometry message with a NaN: skipped, its neighbours bracket the scan.
  const std::string bag = bag_of("bad", 40, w, [](auto& s) { s[25].pose.translation().y() = std::nan(""); });
  run_live("bad", bag, {"_backend:=reference"}, 36);
  EXPECT_EQ(heard("malformed_clouds"), "3");
  EXPECT_EQ(heard("skipped_stamp_order"), "1");
  EXPECT_EQ(heard("malformed_odometry"), "1");
  EXPECT_FALSE(requested_map().empty());
  const std::string log = read_log(node_->log());
  EXPECT_NE(log.find("/rslidar_points message 5 (stamp 1000.500000000): data is"), std::string::npos) << log;
  EXPECT_NE(log.find("/rslidar_points message 20 (stamp 1001.500000000): its stamp is not after"), std::string::npos)
      << log;
  EXPECT_NE(log.find("/odom message 25 (stamp 1002.500000000): position.y is nan"), std::string::npos) << log;
  node_->stop();
}

TEST_F(Live, ABagPlayedAgainIsMappedAgainAndADuplicatedStampIsSkipped) {
  BagWriting w;  // cloud 10 carries cloud 9's stamp
  w.edit_cloud = [](std::size_t i, sensor_msgs::PointCloud2& c) {
    if (i == 10) c.header.stamp.fromSec(c.header.stamp.toSec() - 0.1);
  };
  const std::string bag = bag_of("again", 40, w);
  run_live("again", bag, {"_backend:=reference", "_engine:=hash"}, 39);
  EXPECT_EQ(heard("skipped_stamp_order"), "1");
  // The second play starts 4 s before the first one's end: the clock went
  // back, and every scan of it is mapped again, not refused as out of order.
  play_more("again-2", bag, 78);
  EXPECT_EQ(heard("time_resets"), "1");
  EXPECT_EQ(heard("skipped_stamp_order"), "2");
  const std::string log = read_log(node_->log(), 1 << 20);
  // Named once, by the second play's message that made three far back in
  // a row: its odometry and its clouds come on two connections, in any
  // order, so which topic's is not fixed.
  const std::regex reset(R"((/odom|/rslidar_points) message (\d+) \(stamp [0-9.]+\): the clock went back)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, reset)) << log;
  EXPECT_GE(std::stoi(m[2]), 40) << log;
  EXPECT_LE(std::stoi(m[2]), 42) << log;
  EXPECT_EQ(std::distance(std::sregex_iterator(log.begin(), log.end(), reset), std::sregex_iterator()), 1) << log;
  EXPECT_EQ(heard("skipped_stale"), "0");
  EXPECT_EQ(log.find("TF_REPEATED_DATA"), std::string::npos);  // the node's TF history was cleared with it
  EXPECT_FALSE(requested_map().empty());
  node_->stop();
  EXPECT_EQ(node_->wait(0), 0) << read_log(node_->log());
}

// The bytes of `m` as roscpp sends it, with the four at `at` set to `n`.
template <class M>
std::vector<std::uint8_t> lying(const M& m, std::size_t at, std::uint32_t n) {
  std::vector<std::uint8_t> b(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(b.data(), static_cast<std::uint32_t>(b.size()));
  ros::serialization::serialize(out, m);
  std::memcpy(b.data() + at, &n, 4);
  return b;
}

TEST_F(Live, MessagesWhoseLengthsLieAreCountedBeforeAnyIsDeserialized) {
  run_live("lengths", bag_of("lengths", 10, BagWriting{}), {"_backend:=reference"}, 10);
  ros::NodeHandle nh;
  auto clouds = nh.advertise<ros1::Serialized<sensor_msgs::PointCloud2>>("/rslidar_points", 10);
  auto odometry = nh.advertise<ros1::Serialized<nav_msgs::Odometry>>("/odom", 10);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((!clouds.getNumSubscribers() || !odometry.getNumSubscribers()) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(clouds.getNumSubscribers() && odometry.getNumSubscribers()) << "the node did not subscribe in 20 s";
  // A cloud of no points (frame "rslidar": its header is 23 bytes, then
  // height and width, the fields' count at 31), an odometry message
  // (frame "odom": its child_frame_id's length at 20).
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = ros::Time(2000, 0);
  cloud.header.frame_id = "rslidar";
  nav_msgs::Odometry odom;
  odom.header = cloud.header;
  odom.header.frame_id = "odom";
  odom.child_frame_id = "base_link";
  const std::size_t data_length_at = ros::serialization::serializationLength(cloud) - 5;
  for (const auto& bytes : {lying(cloud, data_length_at, 0xfffffff0u), lying(cloud, 31, 1000000000u),
                            std::vector<std::uint8_t>(10, 0)}) {
    ros1::Serialized<sensor_msgs::PointCloud2> m;
    m.bytes = bytes;
    clouds.publish(m);
  }
  ros1::Serialized<nav_msgs::Odometry> o;
  o.bytes = lying(odom, 20, 0xffffffffu);
  odometry.publish(o);
  wait_for("malformed_clouds", "3", 20);
  wait_for("malformed_odometry", "1", 20);
  const std::string log = read_log(node_->log());
  for (const char* line : {"/rslidar_points message 10 (stamp 2000.000000000): data needs 4294967280 bytes at byte",
                           "/rslidar_points message 11 (stamp 2000.000000000): fields[].name needs",
                           "/rslidar_points message 12 (stamp 0.000000000): header.seq and stamp needs 12 bytes",
                           "/odom message 10 (stamp 2000.000000000): child_frame_id needs 4294967295 bytes"}) {
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
  }
  EXPECT_FALSE(requested_map().empty());
  EXPECT_TRUE(node_->running());
  node_->stop();
  EXPECT_EQ(node_->wait(0), 0) << read_log(node_->log());
}

// Last: the suite's master is replaced.
TEST_F(Live, TheNodeKeepsMappingAcrossAMasterRestart) {
  const std::string before = bag_of("before", 30, BagWriting{});
  const std::string after = bag_of("after", 30, BagWriting{}, [](auto& s) {
    for (auto& scan : s) scan.time += 100;  // recorded later
  });
  run_live("restart", before, {"_backend:=reference"}, 30);
  restart_master();
  // The node notices within a second or two and registers again: then a new
  // publisher reaches it and its service is found through the new master.
  wait_for("master_reconnections", "1", 20);
  play_more("restart-after", after, 60);
  EXPECT_FALSE(requested_map().empty());
  EXPECT_TRUE(node_->running());
  node_->stop();
  EXPECT_EQ(node_->wait(0), 0) << read_log(node_->log());
}

}  // namespace
}  // namespace esoc::test
