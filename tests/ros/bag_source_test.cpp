// Bags in: a bag written from a simulated sequence or from the BALM scans
// maps to the same map as the folder; odometry is interpolated between the
// messages around each scan's stamp; bad messages name themselves.
#include <exception>
#include <filesystem>
#include <iomanip>

#include <nlohmann/json.hpp>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "ros/bag_source.hpp"
#include "bag_writer.hpp"
#include "io/pcd.hpp"
#include "io/atomic_file.hpp"
#include "io/poses.hpp"
#include "io/sequence.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

constexpr double kT0 = 1000;  // bag stamps: the folder's times after this

// A simulated sequence, made once for the whole file.
const std::string& simulated() {
  static const std::string dir = [] {
    const std::string d = temp_dir("bag_sim") + "/seq";
    // Instantaneous sweeps: the bag is compared with the folder, and a smear
    // would add to what the gate's other picks change (the paper's engine
    // maps scans as they are taken).
    const CliResult r = run_cli("simulate --out " + d + " --scans 200 --seed 3 --sweep-time 0");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

Pose3 mount() {
  Pose3 m = Pose3::Identity();
  m.translation() = Eigen::Vector3d(0.12, -0.03, 0.35);
  m.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return m;
}

// The first `scans` of the simulated sequence (0: all) written as a bag.
std::string written(const std::string& name, const BagWriting& w, std::size_t scans = 0) {
  const std::string path = temp_dir(name) + "/seq.bag";
  std::vector<BagScan> all = scans_of_folder(simulated(), kT0);
  if (scans) all.resize(scans);
  write_bag(path, all, w);
  return path;
}

// esoc-lam map of the folder and of the bag with `flags`: both maps.
std::pair<std::vector<float>, std::vector<float>> both_maps(const std::string& bag, const std::string& flags) {
  const std::string out = fs::path(bag).parent_path().string();
  const CliResult a = run_cli("map --input " + simulated() + " --out " + out + "/folder.pcd " + flags);
  EXPECT_EQ(a.exit_code, 0) << a.output;
  const CliResult b = run_cli("map --bag " + bag + " --out " + out + "/bag.pcd " + flags);
  EXPECT_EQ(b.exit_code, 0) << b.output;
  return {read_pcd(out + "/folder.pcd"), read_pcd(out + "/bag.pcd")};
}

TEST(BagSource, Float64CloudsWithExtraFieldsMapLikeTheFolderOnBothEngines) {
  BagWriting w;
  w.float64 = true;
  w.organised = true;
  w.mount = mount();
  const std::string bag = written("bag_f64", w, 120);
  for (const char* flags : {"--backend reference --max-scans 120", "--backend reference --max-scans 120 --engine hash"}) {
    const auto [folder, from_bag] = both_maps(bag, flags);
    EXPECT_FALSE(folder.empty());
    EXPECT_TRUE(same_map_to_rounding(folder, from_bag)) << flags;
  }
}

// The rosbag2 fixtures (tests/data/rosbag2, written by rosbags and the mcap
// library) and the same drive written here as a ROS 1 bag map alike.
TEST(BagSource, TheSameDriveAsARos1BagAndAsRosbag2sMapsAlike) {
  const std::string seq = test_data("rosbag2/seq"), dir = temp_dir("bag_vs_rosbag2");
  BagWriting w;
  w.mount = mount();  // the fixtures' mount
  write_bag(dir + "/seq.bag", scans_of_folder(seq, kT0), w);
  for (const char* engine : {"paper", "hash"}) {
    const std::string flags = std::string(" --backend reference --engine ") + engine;
    const CliResult a = run_cli("map --bag " + dir + "/seq.bag --out " + dir + "/ros1.pcd" + flags);
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const std::vector<float> ros1 = read_pcd(dir + "/ros1.pcd");
    EXPECT_GT(ros1.size(), 3 * 50u);
    for (const char* recording : {"sqlite3", "zstd.mcap", "lz4.mcap", "big_endian.mcap"}) {
      const CliResult b = run_cli("map --bag " + test_data(std::string("rosbag2/") + recording) + " --out " + dir +
                                  "/ros2.pcd" + flags);
      ASSERT_EQ(b.exit_code, 0) << b.output;
      EXPECT_TRUE(same_map_to_rounding(ros1, read_pcd(dir + "/ros2.pcd"))) << engine << " " << recording;
    }
  }
}

TEST(BagSource, BigEndianFloat32CloudsDecodeToTheFolderScans) {
  BagWriting w;
  w.big_endian = true;
  const std::string bag = written("bag_be", w, 40);
  const Sequence seq = Sequence::open(simulated());
  ros1::BagSource source({bag, "", "", "", std::nullopt, false});
  std::size_t n = 0;
  for (Scan scan; source.next(scan); ++n) ASSERT_TRUE(same_bits(scan.xyz, seq.load(n))) << scan.name;
  EXPECT_EQ(n, 40u);
}

TEST(BagSource, OdometryAtAnotherRateIsInterpolatedToTheTruePoses) {
  BagWriting w;
  w.odom_rate_hz = 27;  // not a multiple of the clouds' 10 Hz: no stamp is shared
  w.odom_offset_s = 0.013;
  w.mount = mount();
  const std::string bag = written("bag_rate", w);
  const Sequence seq = Sequence::open(simulated());
  ros1::BagSource source({bag, "", "", "", std::nullopt, false});
  std::vector<double> dt, dr;
  for (Scan scan; source.next(scan);) {
    const Pose3& truth = seq.scan(scan.index).pose;
    dt.push_back((scan.pose->translation() - truth.translation()).norm());
    dr.push_back(Eigen::AngleAxisd(scan.pose->linear().transpose() * truth.linear()).angle() * 180 / M_PI);
  }
  ASSERT_EQ(dt.size(), seq.size());  // the odometry brackets every cloud
  std::vector<double> sorted = dt;
  std::sort(sorted.begin(), sorted.end());
  // Exact (to rounding) where the drive's velocity is constant across the
  // two odometry messages; where it changes (a run ends, a turn starts) the
  // interpolation cuts the corner by at most speed x odometry period.
  EXPECT_LT(sorted[sorted.size() / 2], 1e-9);
  EXPECT_LT(sorted.back(), 0.25 / 27);
  EXPECT_LT(*std::max_element(dr.begin(), dr.end()), 0.6 / 27 * 180 / M_PI);
}

// evaluate's error and coverage of `map` against the simulator's world.
std::pair<double, double> quality(const std::string& map) {
  const std::string q = map + ".json";
  const CliResult r = run_cli("evaluate " + map + " --world " + simulated() + "/world.txt --out " + q);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto doc = nlohmann::json::parse(read_file(q));
  return {doc["map_quality"]["error_share"].get<double>(), doc["map_quality"]["coverage_share"].get<double>()};
}

TEST(BagSource, OdometryAtAnotherRateMapsAsWellAsTheFolder) {
  BagWriting w;
  w.odom_rate_hz = 27;
  w.odom_offset_s = 0.013;
  w.float64 = true;
  const std::string bag = written("bag_rate_map", w), out = fs::path(bag).parent_path().string();
  // The gate sees poses a few millimetres off where the interpolation cuts
  // a corner, so it may pick other scans: the maps are not the same points,
  // but are as right and as complete.
  for (const char* engine : {"paper", "hash"}) {
    both_maps(bag, std::string("--backend reference --engine ") + engine);
    const auto [folder_error, folder_coverage] = quality(out + "/folder.pcd");
    const auto [bag_error, bag_coverage] = quality(out + "/bag.pcd");
    EXPECT_NEAR(bag_error, folder_error, 0.005) << engine;
    EXPECT_NEAR(bag_coverage, folder_coverage, 0.005) << engine;
  }
  // The map's record names the bag: render finds its trajectory there.
  const CliResult r = run_cli("render " + out + "/bag.pcd --out " + out + "/bag.png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("with the trajectory"), std::string::npos) << r.output;
}

TEST(BagSource, ImuHeadingReplacesTheOdometrysDriftingYaw) {
  BagWriting w;
  w.imu = true;
  w.odom_yaw_bias_deg_per_s = 2;  // 8 degrees off by the end
  const std::string bag = written("bag_imu", w, 40);
  const Sequence seq = Sequence::open(simulated());
  for (const bool imu : {false, true}) {
    ros1::BagSource source({bag, "", "", imu ? "/imu" : "", std::nullopt, false});
    double worst = 0;
    for (Scan scan; source.next(scan);)
      worst = std::max(worst, std::fabs(wrap_angle(planar(*scan.pose).yaw - planar(seq.scan(scan.index).pose).yaw)));
    if (imu) EXPECT_LT(worst, 1e-9);
    else EXPECT_GT(worst * 180 / M_PI, 5.0);
  }
}

TEST(BagSource, CloudsOutsideTheOdometryAreCountedAndSkipped) {
  const std::vector<BagScan> scans = scans_of_folder(simulated(), kT0);
  BagWriting w;  // odometry only from the 10th cloud's stamp to the 150th's
  w.odom_begin = scans[10].time;
  w.odom_end = scans[149].time;
  const std::string dir = temp_dir("bag_outside"), bag = dir + "/seq.bag";
  write_bag(bag, scans, w);
  ros1::BagSource source({bag, "", "", "", std::nullopt, false});
  std::vector<double> times;
  for (Scan scan; source.next(scan);) times.push_back(scan.time);
  ASSERT_EQ(times.size(), 140u);
  EXPECT_EQ(times.front(), ros::Time().fromSec(scans[10].time).toSec());
  EXPECT_EQ(source.counts().unbracketed, scans.size() - 140);
  EXPECT_NE(source.describe().find("skipped (no odometry on both sides) " + std::to_string(scans.size() - 140)),
            std::string::npos)
      << source.describe();
  // And in the run's report, beside the drops.
  const std::string report = dir + "/r.json";
  const CliResult r = run_cli("map --bag " + bag + " --backend reference --out " + dir + "/m.pcd --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(report)).at("totals").at("skipped_inputs").at("no_odometry_on_both_sides"),
            scans.size() - 140);
}

TEST(BagSource, ARewoundBagYieldsTheSameScansAndCountsAgain) {
  const std::vector<BagScan> scans = scans_of_folder(simulated(), kT0);
  BagWriting w;  // some clouds outside the odometry, so that skips count too
  w.odom_begin = scans[5].time;
  w.odom_end = scans[59].time;
  const std::string bag = temp_dir("bag_rewind") + "/seq.bag";
  write_bag(bag, {scans.begin(), scans.begin() + 70}, w);
  ros1::BagSource source({bag, "", "", "", std::nullopt, false});
  const auto pass = [&] {
    std::vector<Scan> out;
    for (Scan scan; source.next(scan);) out.push_back(scan);
    return out;
  };
  const std::vector<Scan> first = pass();
  const ros1::BagCounts counts = source.counts();
  ASSERT_EQ(first.size(), 55u);
  for (const bool partly : {false, true}) {
    source.rewind();
    Scan scan;
    if (partly) {  // a pass stopped part way, then rewound
      ASSERT_TRUE(source.next(scan));
      source.rewind();
    }
    const std::vector<Scan> again = pass();
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(again[i].index, first[i].index);
      EXPECT_EQ(again[i].time, first[i].time);
      EXPECT_EQ(again[i].xyz, first[i].xyz);
      EXPECT_TRUE(again[i].pose->matrix() == first[i].pose->matrix()) << i;
      EXPECT_EQ(again[i].name, first[i].name);
    }
    EXPECT_EQ(source.counts().clouds, counts.clouds);
    EXPECT_EQ(source.counts().unbracketed, counts.unbracketed);
  }
}

// What a BagSource yields from `options`: its scans and counts, or the
// error that stopped it (reading or opening).
struct Read {
  std::vector<Scan> scans;
  ros1::BagCounts counts;
  std::string error;
};

Read read_bag(const ros1::BagOptions& options, rosbag::Bag* reuse) {
  Read r;
  try {
    ros1::BagSource source(options, 0, reuse);
    for (Scan scan; source.next(scan);) r.scans.push_back(scan);
    r.counts = source.counts();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

TEST(BagSource, AReusedRosbagBagReadsEachBagAsANewOneDoes) {
  const std::vector<BagScan> scans = scans_of_folder(simulated(), kT0);
  const std::string dir = temp_dir("bag_reuse");
  BagWriting lz4;  // chunks compressed, an IMU, clouds outside the odometry
  lz4.compression = "lz4";
  lz4.imu = true;
  lz4.odom_begin = scans[3].time;
  write_bag(dir + "/lz4.bag", {scans.begin(), scans.begin() + 12}, lz4);
  BagWriting bz2;
  bz2.compression = "bz2";
  write_bag(dir + "/bz2.bag", {scans.begin() + 12, scans.begin() + 20}, bz2);
  BagWriting bad;  // fails at its 5th cloud, part way through
  bad.edit_cloud = [](std::size_t i, sensor_msgs::PointCloud2& c) {
    if (i == 5) c.data.resize(c.data.size() - 5);
  };
  write_bag(dir + "/bad.bag", {scans.begin(), scans.begin() + 8}, bad);
  const std::string lz4_bag = read_file(dir + "/lz4.bag");
  write_atomically(dir + "/cut.bag", [&](std::ostream& o) { o << lz4_bag.substr(0, lz4_bag.size() / 2); });
  const auto options = [&](const char* name, bool imu) {
    return ros1::BagOptions{dir + "/" + name, "", "", imu ? "/imu" : "", std::nullopt, false};
  };
  // Each after each: a failure part way, a bag refused before rosbag opens it.
  const std::vector<ros1::BagOptions> order = {options("lz4.bag", true), options("bad.bag", false),
                                               options("bz2.bag", false), options("cut.bag", true),
                                               options("lz4.bag", false), options("bz2.bag", false)};
  rosbag::Bag reused;
  std::vector<Read> fresh_reads;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Read& fresh = fresh_reads.emplace_back(read_bag(order[k], nullptr));
    const Read again = read_bag(order[k], &reused);
    EXPECT_FALSE(reused.isOpen()) << k;
    EXPECT_EQ(again.error, fresh.error) << k;
    EXPECT_EQ(again.counts.clouds, fresh.counts.clouds) << k;
    EXPECT_EQ(again.counts.unbracketed, fresh.counts.unbracketed) << k;
    EXPECT_EQ(again.counts.imu, fresh.counts.imu) << k;
    ASSERT_EQ(again.scans.size(), fresh.scans.size()) << k;
    for (std::size_t i = 0; i < fresh.scans.size(); ++i) {
      EXPECT_EQ(again.scans[i].xyz, fresh.scans[i].xyz) << k << " " << i;
      EXPECT_TRUE(again.scans[i].pose->matrix() == fresh.scans[i].pose->matrix()) << k << " " << i;
      EXPECT_EQ(again.scans[i].name, fresh.scans[i].name) << k << " " << i;
    }
  }
  // The cases are what they say: two whole bags, one that stops part way, one refused.
  EXPECT_EQ(fresh_reads[0].scans.size(), 9u);
  EXPECT_EQ(fresh_reads[0].counts.unbracketed, 3u);
  EXPECT_EQ(fresh_reads[2].scans.size(), 8u);
  EXPECT_NE(fresh_reads[1].error.find("/rslidar_points message 5"), std::string::npos) << fresh_reads[1].error;
  EXPECT_NE(fresh_reads[3].error.find("not a readable ROS bag: byte"), std::string::npos) << fresh_reads[3].error;
}

TEST(BagSource, BalmScansInABagMapLikeThePcdFolder) {
  // The BALM poses as odometry at each scan's time (the CSV's), the LiDAR
  // frame the odometry's child. A message carries a quaternion, and BALM's
  // matrices are rotations only to about 1e-6, so the folder it is compared
  // with is the same scans with the same quaternions: a TUM pose file.
  const Sequence seq = Sequence::open(test_data("balm_indoor_5m"));
  std::vector<BagScan> scans;
  std::vector<double> times;
  std::vector<Pose3> poses;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    scans.push_back({seq.scan(i).time, seq.load(i), seq.scan(i).pose});
    times.push_back(ros::Time().fromSec(seq.scan(i).time).toSec());
    poses.push_back(seq.scan(i).pose);
  }
  const std::string out = temp_dir("bag_balm"), folder = out + "/balm";
  fs::create_directories(folder);
  fs::create_directory_symlink(test_data("balm_indoor_5m") + "/scans", folder + "/scans");
  write_tum_poses(folder + "/poses.txt", times, poses);
  write_atomically(folder + "/times.txt", [&](std::ostream& o) {
    for (const double t : times) o << std::setprecision(17) << t << "\n";
  });
  BagWriting w;
  w.extra_fields = false;
  write_bag(out + "/balm.bag", scans, w);
  for (const char* engine : {"paper", "hash"}) {
    const std::string flags = std::string(" --backend reference --range 5 --engine ") + engine;
    const CliResult a = run_cli("map --input " + folder + " --out " + out + "/folder.pcd" + flags);
    ASSERT_EQ(a.exit_code, 0) << a.output;
    const CliResult b = run_cli("map --bag " + out + "/balm.bag --out " + out + "/bag.pcd" + flags);
    ASSERT_EQ(b.exit_code, 0) << b.output;
    const std::vector<float> m = read_pcd(out + "/folder.pcd");
    EXPECT_GT(m.size(), 3000u);
    EXPECT_TRUE(same_bits(m, read_pcd(out + "/bag.pcd"))) << engine;
  }
}

TEST(BagSource, WithNoTopicFlagsPicksTheOnlyTopicsOrListsThem) {
  BagWriting w;
  const std::string bag = written("bag_pick", w, 40);
  ros1::BagSource picked({bag, "", "", "", std::nullopt, false});
  EXPECT_EQ(picked.cloud_topic(), "/rslidar_points");
  EXPECT_EQ(picked.odom_topic(), "/odom");
  // A second cloud topic: the command lists them and stops.
  const std::string two = temp_dir("bag_two") + "/two.bag";
  {
    rosbag::Bag in(bag), out(two, rosbag::bagmode::Write);
    for (const rosbag::MessageInstance& m : rosbag::View(in)) {
      out.write(m.getTopic(), m.getTime(), m);
      if (m.getTopic() == "/rslidar_points") out.write("/front/points", m.getTime(), m);
    }
  }
  const CliResult r = run_cli("map --bag " + two + " --out " + temp_dir("bag_two_out") + "/m.pcd");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("2 topics of sensor_msgs/PointCloud2; give --cloud-topic"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/front/points [sensor_msgs/PointCloud2]"), std::string::npos) << r.output;
  const CliResult ok = run_cli("map --bag " + two + " --cloud-topic /front/points --backend reference --out " +
                               temp_dir("bag_two_ok") + "/m.pcd");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// A bag of the first 30 simulated scans with one cloud or odometry edited.
struct Malformed {
  const char* what;
  std::function<void(std::size_t, sensor_msgs::PointCloud2&)> edit;
  const char* expect;  // in the error, after the message's name
};

TEST(BagSource, MalformedMessagesNameTopicIndexAndStampAndExit1) {
  const std::vector<Malformed> cases = {
      {"short data", [](std::size_t i, auto& c) { if (i == 7) c.data.resize(c.data.size() - 5); },
       "/rslidar_points message 7 (stamp 1000.700000000): data is"},
      {"missing x", [](std::size_t i, auto& c) { if (i == 4) c.fields[1].name = "u"; },
       "/rslidar_points message 4 (stamp 1000.400000000): no field x (fields: intensity, u, y, z, ring), expected x, y and z"},
      {"float16 z", [](std::size_t i, auto& c) { if (i == 9) c.fields[3].datatype = sensor_msgs::PointField::UINT16; },
       "/rslidar_points message 9 (stamp 1000.900000000): field z: datatype 4 (uint16), expected float32 (7) or float64 (8)"},
      {"stamp backwards", [](std::size_t i, auto& c) { if (i == 12) c.header.stamp.fromSec(1000.05); },
       "/rslidar_points message 12 (stamp 1000.050000000): its stamp is not after the previous cloud's"},
  };
  std::vector<BagScan> scans = scans_of_folder(simulated(), kT0);
  scans.resize(30);
  for (const Malformed& m : cases) {
    BagWriting w;
    w.edit_cloud = m.edit;
    const std::string dir = temp_dir(std::string("bag_bad_") + std::to_string(&m - cases.data()));
    write_bag(dir + "/bad.bag", scans, w);
    const CliResult r = run_cli("map --bag " + dir + "/bad.bag --backend reference --out " + dir + "/m.pcd");
    EXPECT_EQ(r.exit_code, 1) << m.what << ": " << r.output;
    EXPECT_NE(r.output.find(m.expect), std::string::npos) << m.what << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir + "/m.pcd")) << m.what;
  }
}

TEST(BagSource, OdometryWithNanNamesTheMessageAndExits1) {
  std::vector<BagScan> scans = scans_of_folder(simulated(), kT0);
  scans.resize(30);
  scans[6].pose.translation().y() = std::nan("");
  const std::string dir = temp_dir("bag_nan");
  write_bag(dir + "/bad.bag", scans, BagWriting{});
  const CliResult r = run_cli("map --bag " + dir + "/bad.bag --backend reference --out " + dir + "/m.pcd");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/odom message 6 (stamp 1000.600000000): position.y is nan, expected a finite number"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/m.pcd"));
}

}  // namespace
}  // namespace esoc::test
