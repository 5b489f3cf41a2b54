// Pose files (KITTI, TUM, BALM's 4x4 CSV) and sequence discovery: scans
// paired with poses, or a clear error naming the file and line.
#include <filesystem>
#include <fstream>

#include "io/folder_source.hpp"
#include "io/kitti_bin.hpp"
#include "io/pcd.hpp"
#include "io/pose_pairing.hpp"
#include "io/poses.hpp"
#include "io/sequence.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Poses, ReadsKittiRowsAndDetectsTheFormat) {
  const std::string path = temp_dir("poses") + "/poses.txt";
  write_text(path, "1 0 0 1.5 0 1 0 -2 0 0 1 0.4\n0 -1 0 3 1 0 0 4 0 0 1 0.4\n");
  const PoseFile f = read_poses(path);
  EXPECT_EQ(f.format, PoseFormat::Kitti);
  ASSERT_EQ(f.poses.size(), 2u);
  EXPECT_EQ(f.poses[0].pose.translation(), Eigen::Vector3d(1.5, -2, 0.4));
  EXPECT_NEAR(planar(f.poses[1].pose).yaw, M_PI / 2, 1e-12);
}

TEST(Poses, ReadsTumWithComments) {
  const std::string path = temp_dir("poses") + "/poses.tum";
  write_text(path, "# timestamp tx ty tz qx qy qz qw\n100.5 1 2 3 0 0 0.7071067811865476 0.7071067811865476\n");
  const PoseFile f = read_poses(path);
  EXPECT_EQ(f.format, PoseFormat::Tum);
  ASSERT_EQ(f.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(f.poses[0].time, 100.5);
  EXPECT_NEAR(planar(f.poses[0].pose).yaw, M_PI / 2, 1e-12);
}

TEST(Poses, ReadsTheBalmCsvWithTimestampsInTheLastRow) {
  const PoseFile f = read_poses(test_data("balm_indoor_5m/alidarPose.csv"));
  EXPECT_EQ(f.format, PoseFormat::Csv4x4);
  ASSERT_EQ(f.poses.size(), 177u);
  EXPECT_DOUBLE_EQ(f.poses[0].time, 1630577758.569490);
  EXPECT_DOUBLE_EQ(f.poses[0].pose.translation().x(), -0.005801);
  EXPECT_DOUBLE_EQ(f.poses[0].pose.matrix()(3, 3), 1.0);  // the timestamp is not part of the pose
}

struct BadPose {
  const char* name;
  const char* text;
  const char* message;
};

class PosesMalformed : public ::testing::TestWithParam<BadPose> {};

TEST_P(PosesMalformed, FailNamingFileLineAndField) {
  const std::string path = temp_dir("poses") + "/" + GetParam().name + ".txt";
  write_text(path, GetParam().text);
  const std::string e = error_of([&] { read_poses(path); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find(GetParam().message), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PosesMalformed,
    ::testing::Values(BadPose{"non_numeric", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 x 0 1 0 0 0 0 1 0\n",
                              ":2: field 4: 'x' is not a finite number"},
                      BadPose{"short_kitti", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n",
                              ":2: expected 12 numbers (a 3x4 row-major pose), found 11"},
                      BadPose{"unknown", "1 2 3\n", ":1: cannot tell the pose format"},
                      BadPose{"csv_rows", "1,0,0,0,\n0,1,0,0,\n0,0,1,0,\n", "expected 4 lines per pose"},
                      BadPose{"csv_last_row", "1,0,0,0,\n0,1,0,0,\n0,0,1,0,\n0,1,0,5,\n", ":4: the last row"},
                      BadPose{"tum_zero_quaternion", "1 0 0 0 0 0 0 0\n", ":1: quaternion"},
                      BadPose{"empty", "# nothing\n", "no poses"},
                      BadPose{"absurd_translation", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1e300 0 1 0 0 0 0 1 0\n",
                              ":2: field 4: translation"},
                      BadPose{"far_translation", "1 0 0 0 0 1 0 2e5 0 0 1 0\n", ":1: field 8: translation 200000"},
                      BadPose{"not_a_rotation", "1 0 0 0 0 2 0 0 0 0 1 0\n",
                              ":1: fields 1-3, 5-7, 9-11: not a rotation matrix"},
                      BadPose{"reflection", "1 0 0 0 0 1 0 0 0 0 -1 0\n", ":1: fields 1-3, 5-7, 9-11: not a rotation"},
                      BadPose{"csv_not_a_rotation", "1,0,0,0,\n0,1,0,0,\n0,0.5,1,0,\n0,0,0,5,\n",
                              ":1: rows 1-3, values 1-3: not a rotation"},
                      BadPose{"tum_absurd_translation", "1 0 0 -1e300 0 0 0 1\n", ":1: field 4: translation"}),
    [](const auto& info) { return std::string(info.param.name); });

// KITTI's calib.txt: the cameras' projections, then the LiDAR's mounting.
TEST(KittiCalibration, ReadsTheTrLineAmongTheOthers) {
  const std::string path = temp_dir("calib") + "/calib.txt";
  write_text(path,
             "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\nTr: 0 -1 0 -0.01 0 0 -1 -0.05 1 0 0 -0.29\n");
  const Pose3 tr = read_kitti_calibration(path);
  EXPECT_EQ(tr.translation(), Eigen::Vector3d(-0.01, -0.05, -0.29));
  // The LiDAR's forward axis (x) is the camera's (z).
  EXPECT_TRUE((tr.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ()));
}

class CalibrationMalformed : public ::testing::TestWithParam<BadPose> {};

TEST_P(CalibrationMalformed, FailsNamingFileLineAndField) {
  const std::string path = temp_dir("calib") + "/" + GetParam().name + ".txt";
  write_text(path, GetParam().text);
  const std::string e = error_of([&] { read_kitti_calibration(path); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find(GetParam().message), std::string::npos) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CalibrationMalformed,
    ::testing::Values(BadPose{"no_tr", "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n", "no 'Tr:' line"},
                      BadPose{"short_tr", "P0: 1\nTr: 1 0 0 0 0 1 0 0 0 0 1\n", ":2: expected 12 numbers"},
                      BadPose{"non_numeric_tr", "Tr: 1 0 0 0 0 1 0 0 0 0 1 z\n", ":1: field 12: 'z' is not a finite"},
                      BadPose{"tr_not_a_rotation", "Tr: 1 0 0 0 0 1 0 0 0 0 3 0\n", ":1: fields 1-3, 5-7, 9-11"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(KittiCalibration, AMissingFileIsAnErrorNamingIt) {
  const std::string path = temp_dir("calib") + "/absent.txt";
  EXPECT_NE(error_of([&] { read_kitti_calibration(path); }).find(path + ": cannot open"), std::string::npos);
}

// A KITTI sequence of `scans` scans with `poses` poses.
std::string kitti_sequence(std::size_t scans, std::size_t poses) {
  const std::string dir = temp_dir("kitti");
  fs::create_directories(dir + "/velodyne");
  for (std::size_t i = 0; i < scans; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/velodyne/%06zu.bin", i);
    write_kitti_bin(dir + name, random_cloud(i, 10, 1.0f), 0.0f);
  }
  std::string text;
  for (std::size_t i = 0; i < poses; ++i) text += "1 0 0 " + std::to_string(i) + " 0 1 0 0 0 0 1 0\n";
  write_text(dir + "/poses.txt", text);
  return dir;
}

TEST(Sequence, PairsKittiScansWithTheirPoseLines) {
  const Sequence seq = Sequence::open(kitti_sequence(3, 3));
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_EQ(seq.scan(2).pose.translation().x(), 2.0);
  EXPECT_TRUE(same_bits(seq.load(1), random_cloud(1, 10, 1.0f)));
}

TEST(Sequence, FewerPosesThanScansIsAnErrorNamingTheScan) {
  const std::string dir = kitti_sequence(3, 2);
  const std::string e = error_of([&] { Sequence::open(dir); });
  EXPECT_NE(e.find("000002.bin: needs pose 2 but " + dir + "/poses.txt has only 2 poses"), std::string::npos) << e;
}

TEST(Sequence, ANumberTooLongForAScanNameIsAnErrorNamingTheFile) {
  const std::string dir = kitti_sequence(1, 1);
  const std::string name = dir + "/velodyne/123456789012345678901234.bin";
  write_kitti_bin(name, random_cloud(1, 10, 1.0f), 0.0f);
  const std::string e = error_of([&] { Sequence::open(dir); });
  EXPECT_NE(e.find(name + ": the number 123456789012345678901234 in the file name does not fit"), std::string::npos)
      << e;
}

TEST(Sequence, ADirectoryOrDanglingLinkNamedLikeAScanIsAnError) {
  const std::string dir = kitti_sequence(1, 2);
  fs::create_directory(dir + "/velodyne/000020.bin");
  std::string e = error_of([&] { Sequence::open(dir); });
  EXPECT_NE(e.find("000020.bin: named like a scan but a directory"), std::string::npos) << e;
  fs::remove(dir + "/velodyne/000020.bin");
  fs::create_symlink(dir + "/missing.bin", dir + "/velodyne/000001.bin");
  e = error_of([&] { Sequence::open(dir); });
  EXPECT_NE(e.find("000001.bin: named like a scan but a dangling link"), std::string::npos) << e;
}

TEST(PosePairing, ByIndexAndByTimeOrAnErrorNamingTheScan) {
  const std::string dir = temp_dir("pairing");
  write_text(dir + "/p.tum", "10 0 0 0 0 0 0 1\n# between\n11 1 0 0 0 0 0 1\n12 2 0 0 0 0 0 1\n");
  write_text(dir + "/shuffled.tum", "12 2 0 0 0 0 0 1\n10 0 0 0 0 0 0 1\n11 1 0 0 0 0 0 1\n");
  const PoseIndex f = PoseIndex::open(dir + "/p.tum"), shuffled = PoseIndex::open(dir + "/shuffled.tum");
  EXPECT_EQ(f.at(pose_by_index(f, 2, "s")).pose.translation().x(), 2.0);
  EXPECT_EQ(f.at(2).line, 4u);
  for (const PoseIndex* p : {&f, &shuffled}) {  // a binary search when the times ascend, else a scan
    EXPECT_EQ(p->at(pose_by_time(*p, 11.04, 0.05, "s")).pose.translation().x(), 1.0);
    EXPECT_EQ(p->at(pose_by_time(*p, 9.99, 0.05, "s")).pose.translation().x(), 0.0);
    EXPECT_EQ(p->at(pose_by_time(*p, 12.01, 0.05, "s")).pose.translation().x(), 2.0);
  }
  EXPECT_NE(error_of([&] { pose_by_index(f, 3, "s.bin"); }).find("s.bin: needs pose 3 but " + dir + "/p.tum has only 3"),
            std::string::npos);
  EXPECT_NE(error_of([&] { pose_by_time(f, 11.4, 0.05, "s.pcd"); }).find("s.pcd: no pose in " + dir + "/p.tum within"),
            std::string::npos);
}

TEST(FolderSource, YieldsEveryScanInOrderWithItsPoseAndTime) {
  const std::string dir = kitti_sequence(4, 4);
  write_text(dir + "/times.txt", "0.5\n0.6\n0.7\n0.8\n");
  const Sequence seq = Sequence::open(dir);
  FolderSource source(seq, 3);
  ASSERT_EQ(source.size(), std::optional<std::size_t>(3));
  Scan scan;
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(source.next(scan));
    EXPECT_EQ(scan.index, i);
    EXPECT_TRUE(scan.has_time);
    EXPECT_DOUBLE_EQ(scan.time, 0.5 + 0.1 * i);
    ASSERT_TRUE(scan.pose);
    EXPECT_EQ(scan.pose->translation().x(), double(i));
    EXPECT_TRUE(same_bits(scan.xyz, random_cloud(i, 10, 1.0f)));
  }
  EXPECT_FALSE(source.next(scan));
}

TEST(Sequence, TruncatedBinIsAnErrorNamingTheFile) {
  const std::string dir = kitti_sequence(1, 1);
  const std::string bin = dir + "/velodyne/000000.bin";
  fs::resize_file(bin, 150);
  const Sequence seq = Sequence::open(dir);
  const std::string e = error_of([&] { seq.load(0); });
  EXPECT_NE(e.find(bin + ": 150 bytes is not a whole number of 16-byte points"), std::string::npos) << e;
}

TEST(Sequence, MissingDirectoryAndMissingPosesAreErrors) {
  EXPECT_NE(error_of([] { Sequence::open("/nonexistent/seq"); }).find("/nonexistent/seq: not a directory"),
            std::string::npos);
  const std::string dir = kitti_sequence(1, 1);
  fs::remove(dir + "/poses.txt");
  EXPECT_NE(error_of([&] { Sequence::open(dir); }).find("no pose file"), std::string::npos);
}

TEST(Sequence, PairsPcdScansWithTumPosesByTimeFromTheirNames) {
  const std::string dir = temp_dir("tum");
  write_pcd(dir + "/1691031766781547066.pcd", {1, 2, 3});
  write_pcd(dir + "/1691031766880833506.pcd", {4, 5, 6});
  write_text(dir + "/poses.txt",
             "1691031766.78 0 0 0 0 0 0 1\n1691031766.83 5 0 0 0 0 0 1\n1691031766.88 9 0 0 0 0 0 1\n");
  const Sequence seq = Sequence::open(dir);
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_EQ(seq.scan(0).pose.translation().x(), 0.0);
  EXPECT_EQ(seq.scan(1).pose.translation().x(), 9.0);
  SequenceOptions strict;
  strict.time_tolerance_s = 0.0001;
  EXPECT_NE(error_of([&] { Sequence::open(dir, strict); }).find("no pose in"), std::string::npos);
}

TEST(Sequence, NamesOfOnePatternAndNamesOfManyListInNumberOrder) {
  // 000000.bin .. : kept as numbers; 1.pcd, 10.pcd, 2.pcd, scan_3.pcd: kept as names.
  const Sequence kitti = Sequence::open(kitti_sequence(12, 12));
  ASSERT_EQ(kitti.size(), 12u);
  EXPECT_EQ(fs::path(kitti.path(11)).filename(), "000011.bin");
  EXPECT_EQ(kitti.scan(11).pose.translation().x(), 11.0);
  const std::string dir = temp_dir("mixed");
  for (const char* name : {"1.pcd", "10.pcd", "2.pcd", "scan_3.pcd"}) write_pcd(dir + "/" + name, {1, 2, 3});
  std::string poses;
  for (int i = 0; i <= 10; ++i) poses += "1 0 0 " + std::to_string(i) + " 0 1 0 0 0 0 1 0\n";
  write_text(dir + "/poses.txt", poses);
  const Sequence mixed = Sequence::open(dir);
  std::vector<std::string> order;
  for (std::size_t i = 0; i < mixed.size(); ++i) order.push_back(fs::path(mixed.path(i)).filename().string());
  EXPECT_EQ(order, (std::vector<std::string>{"1.pcd", "2.pcd", "scan_3.pcd", "10.pcd"}));
  EXPECT_EQ(mixed.scan(3).pose.translation().x(), 10.0);
  write_pcd(dir + "/02.pcd", {1, 2, 3});
  EXPECT_NE(error_of([&] { Sequence::open(dir); }).find("same number as"), std::string::npos);
}

TEST(Sequence, OpensTheBalmLayoutWithItsCsvPoses) {
  const Sequence seq = Sequence::open(test_data("balm_indoor_5m"));
  ASSERT_EQ(seq.size(), 24u);
  EXPECT_NE(seq.scan(0).path.find("full127.pcd"), std::string::npos);
  const PoseFile poses = read_poses(seq.pose_path());
  EXPECT_TRUE(seq.scan(0).pose.isApprox(poses.poses[127].pose));
  EXPECT_TRUE(seq.scan(23).pose.isApprox(poses.poses[150].pose));
}

}  // namespace
}  // namespace esoc::test
