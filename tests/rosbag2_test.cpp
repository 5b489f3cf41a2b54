// rosbag2 recordings (ros2/): the fixtures in tests/data/rosbag2, written by
// rosbags and the mcap library from one simulated drive, map like that
// drive's folder, whichever storage, compression and byte order; broken
// files end the run naming the file, the byte or message, and what was
// expected, with no output written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <sqlite3.h>
#include <sys/stat.h>

#include "io/pcd.hpp"
#include "io/sequence.hpp"
#include "ros2/bag_source.hpp"
#include "ros2/cdr.hpp"
#include "ros2/run_messages.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

const char* const kRecordings[] = {"sqlite3",           "mcap",           "zstd.mcap",       "lz4.mcap",
                                   "uncompressed.mcap", "unchunked.mcap", "big_endian.mcap", "no_summary.mcap",
                                   "split"};

std::string fixture(const std::string& name) { return test_data("rosbag2/" + name); }

std::vector<std::uint8_t> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::uint64_t u64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t(b[at + i]) << (8 * i);
  return v;
}

// The offset of the first top-level record with `opcode`.
std::size_t first_record(const std::vector<std::uint8_t>& b, std::uint8_t opcode) {
  for (std::size_t at = 8; at + 9 <= b.size(); at += 9 + u64(b, at + 1))
    if (b[at] == opcode) return at;
  ADD_FAILURE() << "no record " << int(opcode);
  return 0;
}

// The file with its data section's CRC unset (0), so that an edit meets the
// check it is aimed at rather than that one.
void unset_data_crc(std::vector<std::uint8_t>& b) {
  const std::size_t data_end = first_record(b, 0x0F);
  for (int i = 0; i < 4; ++i) b[data_end + 9 + i] = 0;
}

// esoc-lam map of `recording`: its exit code and output; no map may be left.
CliResult map_of(const std::string& recording, const std::string& flags = "") {
  const std::string out = temp_dir("rosbag2_out") + "/map.pcd";
  // Under a deadline: a reader that waits (on a FIFO, say) fails rather than hangs.
  const CliResult r = run_cli("map --backend reference --bag " + recording + " --out " + out + " " + flags, "timeout -s KILL 60");
  if (r.exit_code != 0) {
    EXPECT_FALSE(fs::exists(out)) << "a failed run left its map";
  }
  return r;
}

// The fixture edited by `edit`, as a new file.
std::string edited(const std::string& name, const std::string& as,
                   const std::function<void(std::vector<std::uint8_t>&)>& edit) {
  std::vector<std::uint8_t> b = bytes_of(fixture(name));
  edit(b);
  const std::string path = temp_dir("rosbag2_edit") + "/" + as;
  write_bytes(path, b);
  return path;
}

TEST(Rosbag2, EveryKindOfRecordingMapsLikeItsFolderOnBothEngines) {
  const std::string dir = temp_dir("rosbag2_maps");
  for (const char* engine : {"paper", "hash"}) {
    const std::string flags = std::string(" --backend reference --engine ") + engine;
    const CliResult f = run_cli("map --input " + fixture("seq") + " --out " + dir + "/folder.pcd" + flags);
    ASSERT_EQ(f.exit_code, 0) << f.output;
    const std::vector<float> folder = read_pcd(dir + "/folder.pcd");
    ASSERT_GT(folder.size(), 3 * 50u) << engine;
    std::vector<float> first;
    for (const char* name : kRecordings) {
      const std::string out = dir + "/" + name + ".pcd";
      const CliResult r = run_cli("map --bag " + fixture(name) + " --out " + out + flags);
      ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
      const std::vector<float> map = read_pcd(out);
      EXPECT_TRUE(same_map_to_rounding(folder, map)) << engine << " " << name;
      // Every storage, compression and byte order decodes the same values.
      if (first.empty()) first = map;
      EXPECT_TRUE(same_bits(first, map)) << engine << " " << name;
    }
  }
}

TEST(Rosbag2, CloudsAndPosesDecodeToTheFolderInEitherByteOrder) {
  const Sequence seq = Sequence::open(fixture("seq"));
  for (const char* name : {"zstd.mcap", "big_endian.mcap", "sqlite3"}) {
    ros2::BagSource source({fixture(name), "", "", "", std::nullopt, false});
    std::size_t n = 0;
    for (Scan scan; source.next(scan); ++n) {
      ASSERT_TRUE(same_bits(scan.xyz, seq.load(n))) << name << " " << scan.name;
      ASSERT_TRUE(scan.pose);
      EXPECT_LT((scan.pose->matrix() - seq.scan(n).pose.matrix()).cwiseAbs().maxCoeff(), 1e-9) << name << " " << n;
      EXPECT_NEAR(scan.time, 1000 + seq.scan(n).time, 1e-9);
    }
    EXPECT_EQ(n, seq.size()) << name;
    EXPECT_NE(source.describe().find("mount: /tf_static base_link -> rslidar"), std::string::npos) << source.describe();
  }
}

TEST(Rosbag2, TheMountComesFromTfWhenTheRecordingHasNoStaticTransforms) {
  ros2::BagSource source({fixture("lz4.mcap"), "", "", "", std::nullopt, false});
  Scan scan;
  ASSERT_TRUE(source.next(scan));
  EXPECT_NE(source.describe().find("mount: /tf base_link -> rslidar"), std::string::npos) << source.describe();
}

TEST(Rosbag2, ATopicMissingOrOfAnotherTypeIsRefusedListingTheTopics) {
  const CliResult missing = map_of(fixture("zstd.mcap"), "--cloud-topic /points");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("no topic /points (--cloud-topic)"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("/odom [nav_msgs/msg/Odometry]"), std::string::npos) << missing.output;
  const CliResult wrong = map_of(fixture("sqlite3"), "--cloud-topic /odom");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("topic /odom is nav_msgs/msg/Odometry, expected sensor_msgs/msg/PointCloud2"),
            std::string::npos)
      << wrong.output;
}

TEST(Rosbag2, AFileCutInsideARecordNamesTheByte) {
  const std::string cut = edited("uncompressed.mcap", "cut.mcap", [](auto& b) { b.resize(b.size() / 2); });
  const CliResult r = map_of(cut);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("cut.mcap: byte "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("runs past the end of the file"), std::string::npos) << r.output;
}

TEST(Rosbag2, ARecordLengthPastItsChunkIsRefused) {
  const std::string bad = edited("uncompressed.mcap", "length.mcap", [](auto& b) {
    unset_data_crc(b);
    const std::size_t chunk = first_record(b, 0x06);
    // The chunk's first inner record: after the chunk's 8+8+8+4 bytes, its
    // compression string (empty) and its records' length.
    const std::size_t inner = chunk + 9 + 28 + 4 + 8;
    for (int i = 0; i < 8; ++i) b[inner + 1 + i] = 0xFF;
    // Its CRC unset too, so the length is what is met.
    for (int i = 0; i < 4; ++i) b[chunk + 9 + 24 + i] = 0;
  });
  const CliResult r = map_of(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("runs past the chunk's end"), std::string::npos) << r.output;
}

TEST(Rosbag2, AnUnknownChunkCompressionIsNamed) {
  const std::string bad = edited("zstd.mcap", "zstx.mcap", [](auto& b) {
    unset_data_crc(b);
    const std::size_t chunk = first_record(b, 0x06);
    ASSERT_EQ(std::string(b.begin() + long(chunk + 9 + 32), b.begin() + long(chunk + 9 + 36)), "zstd");
    b[chunk + 9 + 35] = 'x';
  });
  const CliResult r = map_of(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("chunk compression \"zstx\", expected zstd, lz4 or none"), std::string::npos) << r.output;
}

TEST(Rosbag2, ACorruptChunkFailsItsCrc) {
  const auto flip = [](std::vector<std::uint8_t>& b) { b[first_record(b, 0x06) + 200] ^= 0x10; };
  const std::string data = edited("uncompressed.mcap", "data_crc.mcap", flip);
  const CliResult d = map_of(data);
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.output.find("the data section's CRC does not match its bytes"), std::string::npos) << d.output;
  const std::string chunk = edited("uncompressed.mcap", "chunk_crc.mcap", [&](auto& b) {
    unset_data_crc(b);
    flip(b);
  });
  const CliResult c = map_of(chunk);
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.output.find("the chunk's CRC does not match its records"), std::string::npos) << c.output;
}

TEST(Rosbag2, AChannelNotEncodedAsCdrIsRefused) {
  const std::string bad = edited("zstd.mcap", "xdr.mcap", [](auto& b) {
    // The summary's copy of the odometry channel (what a reader with a summary takes).
    const std::size_t summary = u64(b, b.size() - 8 - 20);
    const std::string odom = "/odom";
    const auto at = std::search(b.begin() + long(summary), b.end(), odom.begin(), odom.end());
    ASSERT_NE(at, b.end());
    ASSERT_EQ(std::string(at + 5 + 4, at + 5 + 7), "cdr");  // after the topic, the encoding's length
    *(at + 5 + 4) = 'x';
    for (int i = 0; i < 4; ++i) b[b.size() - 8 - 4 + i] = 0;  // the summary's CRC unset
  });
  const CliResult r = map_of(bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("topic /odom is encoded as \"xdr\", expected cdr"), std::string::npos) << r.output;
}

TEST(Rosbag2, AMessageShorterThanItsFieldsNamesFileTopicIndexAndStamp) {
  const std::string dir = temp_dir("rosbag2_short") + "/rec";
  fs::copy(fixture("sqlite3"), dir);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir + "/sqlite3.db3").c_str(), &db), SQLITE_OK);
  // The third cloud cut inside its fields list.
  const char* sql =
      "UPDATE messages SET data = substr(data, 1, 40) WHERE id = (SELECT m.id FROM messages m JOIN topics t ON "
      "m.topic_id = t.id WHERE t.name = '/rslidar_points' ORDER BY m.timestamp LIMIT 1 OFFSET 2)";
  EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
  const CliResult r = map_of(dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("sqlite3.db3: /rslidar_points message 2 (stamp 1000.200000000): fields"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("fields has 5 elements of at least 13 bytes, but 4 bytes are left"), std::string::npos)
      << r.output;
}

TEST(Rosbag2, MetadataThatIsNotRosbag2sNamesItsLine) {
  const std::string dir = temp_dir("rosbag2_meta") + "/rec";
  fs::copy(fixture("split"), dir);
  {
    std::ofstream(dir + "/metadata.yaml", std::ios::app) << "  relative_file_paths: [unclosed\n";
  }
  const CliResult r = map_of(dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("metadata.yaml: line "), std::string::npos) << r.output;
  fs::remove(dir + "/split_1.mcap");
  fs::copy(fixture("split/metadata.yaml"), dir + "/metadata.yaml", fs::copy_options::overwrite_existing);
  const CliResult gone = map_of(dir);
  EXPECT_EQ(gone.exit_code, 1);
  EXPECT_NE(gone.output.find("split_1.mcap: cannot"), std::string::npos) << gone.output;
}

TEST(Rosbag2, AFolderWithoutMetadataIsReadInSplitOrder) {
  const std::string dir = temp_dir("rosbag2_nometa") + "/rec";
  fs::copy(fixture("split"), dir);
  fs::remove(dir + "/metadata.yaml");
  const CliResult a = run_cli("map --backend reference --bag " + dir + " --out " + dir + "/../a.pcd");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CliResult b = run_cli("map --backend reference --bag " + fixture("zstd.mcap") + " --out " + dir + "/../b.pcd");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_TRUE(same_bits(read_pcd(dir + "/../a.pcd"), read_pcd(dir + "/../b.pcd")));
}

// Neither reader opens a FIFO to wait for a writer (found by hand: ROS 1's
// bag check waited for ever, and a signal did not end it).
TEST(Rosbag2, AFifoGivenAsARecordingIsRefusedNotWaitedOn) {
  const std::string dir = temp_dir("rosbag2_fifo");
  for (const char* name : {"/run.mcap", "/run.bag"}) {
    ASSERT_EQ(::mkfifo((dir + name).c_str(), 0600), 0);
    const CliResult r = map_of(dir + name);
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  }
}

TEST(Rosbag2, EvaluateAndRenderReadTheRecordingAgainFromTheMapsRecord) {
  const std::string dir = temp_dir("rosbag2_evaluate");
  const CliResult m = run_cli("map --backend reference --engine hash --bag " + fixture("split") + " --out " + dir +
                              "/map.pcd");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const CliResult e = run_cli("evaluate " + dir + "/map.pcd --out " + dir + "/q.json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_NE(e.output.find("observed surface"), std::string::npos) << e.output;  // the recording's scans re-read
  const CliResult r = run_cli("render " + dir + "/map.pcd --out " + dir + "/map.png");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("with the trajectory"), std::string::npos) << r.output;
}

// A rosbag2 SQLite file written here (rows through SQLite, messages through
// the project's CDR writer): the simulated room's scans on /points in frame
// base_link, each scan's true pose as Odometry on /odom, logged (the order
// a reader takes them in) `odom_delay_s` after its stamp.
std::string written_db3(const std::string& dir, const std::string& seq_dir, double odom_delay_s) {
  const std::string path = dir + "/rec.db3";
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const char* schema =
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format "
      "TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
      "data BLOB NOT NULL);"
      "INSERT INTO topics VALUES (1, '/points', 'sensor_msgs/msg/PointCloud2', 'cdr', ''),"
      "(2, '/odom', 'nav_msgs/msg/Odometry', 'cdr', '');";
  EXPECT_EQ(sqlite3_exec(db, schema, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)", -1, &insert, nullptr);
  const auto add = [&](int topic, double log_s, const std::vector<std::uint8_t>& data) {
    sqlite3_bind_int(insert, 1, topic);
    sqlite3_bind_int64(insert, 2, static_cast<sqlite3_int64>(log_s * 1e9));
    sqlite3_bind_blob(insert, 3, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
    EXPECT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_reset(insert);
  };
  sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
  const Sequence seq = Sequence::open(seq_dir);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const double t = 1000 + seq.scan(i).time;
    add(1, t, ros2::cloud_cdr(seq.load(i), ros2::stamp_of(t), "base_link"));
    ros2::CdrWriter w;
    const ros2::Stamp s = ros2::stamp_of(t);
    w.write(s.sec);
    w.write(s.nanosec);
    w.string("odom");
    w.string("base_link");
    const Pose3& p = seq.scan(i).pose;
    const Eigen::Quaterniond q(p.linear());
    for (const double v : {p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()})
      w.write(v);
    for (int k = 0; k < 36 + 6 + 36; ++k) w.write(0.0);  // covariance, twist, its covariance
    add(2, t + odom_delay_s, w.data());
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_finalize(insert);
  sqlite3_close(db);
  return path;
}

// The clouds are read with the odometry in one pass, each waiting for the
// odometry past its stamp: odometry logged 1 s late (10 clouds ahead) or
// after every cloud (100 ahead: past the read-ahead, the odometry is read
// in a pass of its own first) poses every scan as it does in time.
TEST(Rosbag2, OdometryLoggedLateOrAfterEveryCloudPosesTheScansAlike) {
  const std::string dir = temp_dir("rosbag2_late");
  const std::string seq = simulated("rosbag2_late_seq", 100);
  std::vector<std::vector<Pose3>> runs;
  for (const double delay : {0.0, 1.0, 1e4}) {
    const std::string sub = dir + "/" + std::to_string(runs.size());
    fs::create_directories(sub);
    ros2::BagSource source({written_db3(sub, seq, delay), "", "", "", std::nullopt, false});
    std::vector<Pose3> poses;
    for (Scan scan; source.next(scan);) {
      ASSERT_TRUE(scan.pose) << scan.name;
      poses.push_back(*scan.pose);
    }
    EXPECT_EQ(poses.size(), 100u) << "odometry " << delay << " s late";
    EXPECT_EQ(source.counts().odometry, 100u);
    runs.push_back(poses);
  }
  for (std::size_t r = 1; r < runs.size(); ++r)
    for (std::size_t i = 0; i < runs[0].size(); ++i)
      ASSERT_TRUE(runs[r][i].isApprox(runs[0][i], 0)) << "run " << r << " scan " << i;
}

}  // namespace
}  // namespace esoc::test
