// Bags checked before rosbag reads them (ros/bag_check) and messages before
// roscpp deserializes them (ros/serialized_check): the bags rosbag writes
// pass in each compression and map alike; each corruption that would make
// rosbag allocate gigabytes or read past its buffers is refused naming the
// bag and the byte, by the command too (exit 1, nothing written).
#include "ros/bag_check.hpp"

#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <sensor_msgs/Imu.h>
#include <tf2_msgs/TFMessage.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "bag_writer.hpp"
#include "io/pcd.hpp"
#include "ros/serialized_check.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

namespace fs = std::filesystem;

// A bag of the first 20 scans of a small simulated sequence.
std::string bag(const std::string& name, const std::string& compression) {
  static const std::string seq = [] {
    const std::string d = temp_dir("bag_check_sim") + "/seq";
    const CliResult r = run_cli("simulate --out " + d + " --scans 20 --seed 5");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  const std::string path = temp_dir(name) + "/" + compression + ".bag";
  BagWriting w;
  w.compression = compression;
  write_bag(path, scans_of_folder(seq, 1000), w);
  return path;
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// Where `field` (e.g. "op=\x05") first occurs at or after `from`; the
// field's value starts there + its length.
std::size_t find(const std::string& bytes, const std::string& field, std::size_t from = 0) {
  const std::size_t at = bytes.find(field, from);
  EXPECT_NE(at, std::string::npos) << "no " << field;
  return at;
}

void put_u32(std::string& bytes, std::size_t at, std::uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

::testing::AssertionResult refused(const std::string& path, const std::string& expect) {
  try {
    ros1::check_bag(path);
    return ::testing::AssertionFailure() << "accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.find(path + ": not a readable ROS bag: byte ") != 0 || what.find(expect) == std::string::npos)
      return ::testing::AssertionFailure() << what;
    return ::testing::AssertionSuccess();
  }
}

TEST(BagCheck, BagsRosbagWritesPassInEachCompressionAndMapAlike) {
  std::vector<float> first;
  for (const char* c : {"none", "bz2", "lz4"}) {
    const std::string path = bag("bag_check_ok", c);
    const ros1::BagCheck check = ros1::check_bag(path);
    EXPECT_EQ(check.connections, 3u) << c;  // /tf_static, /odom, /rslidar_points
    EXPECT_EQ(check.messages, 41u) << c;    // a transform, 20 odometry, 20 clouds
    EXPECT_GE(check.chunks, 1u) << c;
    const std::string out = fs::path(path).parent_path().string() + "/" + c + ".pcd";
    const CliResult r = run_cli("map --bag " + path + " --backend reference --out " + out);
    ASSERT_EQ(r.exit_code, 0) << c << ": " << r.output;
    const std::vector<float> map = read_pcd(out);
    if (first.empty()) first = map;
    EXPECT_EQ(map, first) << c;
  }
}

TEST(BagCheck, EachCorruptionIsRefusedNamingTheBagAndTheByte) {
  const std::string good = read_file(bag("bag_check_bad", "none"));
  const std::string lz4 = read_file(bag("bag_check_bad_lz4", "lz4"));
  const std::string dir = temp_dir("bag_check_cases");
  struct Case {
    const char* what;
    std::string bytes;
    const char* expect;
  };
  std::vector<Case> cases;
  const auto edited = [&](const std::string& from, auto edit) {
    std::string b = from;
    edit(b);
    return b;
  };
  cases.push_back({"version", edited(good, [](std::string& b) { b[10] = '1'; }), "expected the version line"});
  cases.push_back({"header length", edited(good, [](std::string& b) { put_u32(b, 13, 0xfffffff0u); }),
                   "bag header of 4294967280 bytes runs past the end of the file"});
  cases.push_back({"index_pos",
                   edited(good,
                          [&](std::string& b) {
                            const std::uint64_t past = b.size() + 100;
                            std::memcpy(&b[find(b, "index_pos=") + 10], &past, 8);
                          }),
                   "connection of 4 bytes runs past the end of the file"});
  cases.push_back({"unindexed",
                   edited(good, [&](std::string& b) { std::memset(&b[find(b, "index_pos=") + 10], 0, 8); }),
                   "not indexed"});
  cases.push_back({"truncated", good.substr(0, good.size() / 2), "runs past the end of the file"});
  cases.push_back(
      {"chunk size",
       edited(good,
              [&](std::string& b) { put_u32(b, find(b, "size=", find(b, std::string("op=\x05", 4))) + 5, 12345); }),
       "uncompressed chunk of"});
  cases.push_back({"lz4 size",
                   edited(lz4,
                          [&](std::string& b) {
                            put_u32(b, find(b, "size=", find(b, std::string("op=\x05", 4))) + 5, 0xffffffffu);
                          }),
                   "a chunk that decompresses to 4294967295 bytes, more than the 268435456"});
  cases.push_back({"lz4 data",
                   edited(lz4,
                          [&](std::string& b) {
                            const std::size_t data = find(b, "size=", find(b, std::string("op=\x05", 4))) + 13;
                            for (std::size_t i = 0; i < 64; ++i) b[data + 40 + i] = char(0xa5);
                          }),
                   "lz4 chunk data does not decompress to its"});
  cases.push_back({"index offset",
                   edited(good,
                          [&](std::string& b) {
                            // the first index record after the chunk: ver, then data_len, then (sec, nsec, offset)
                            const std::size_t ver = find(b, "ver=", find(b, std::string("op=\x04", 4))) + 4;
                            put_u32(b, ver + 4 + 4 + 8, 0x7fffffffu);
                          }),
                   "index entry at offset 2147483647 in the chunk: no record header there"});
  cases.push_back({"message length",
                   edited(good,
                          [&](std::string& b) {
                            // the chunk's first message: its header ends with time=, then data_len
                            const std::size_t time = find(b, "time=", find(b, std::string("op=\x02", 4))) + 5;
                            put_u32(b, time + 8, 0xfffffff0u);
                          }),
                   "a message of 4294967280 bytes past the chunk"});
  cases.push_back({"field length",
                   edited(good, [&](std::string& b) { put_u32(b, find(b, "index_pos=") - 4, 0x7fffffffu); }),
                   "a header field of 2147483647 bytes runs past the header's end"});
  for (const Case& c : cases) {
    const std::string path = dir + "/case" + std::to_string(&c - cases.data()) + ".bag";
    write_bytes(path, c.bytes);
    EXPECT_TRUE(refused(path, c.expect)) << c.what;
  }
  // The command: exit 1, the same words, nothing written.
  const std::string path = dir + "/case9.bag";  // the message length
  const CliResult r = run_cli("map --bag " + path + " --backend reference --out " + dir + "/m.pcd");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("a message of 4294967280 bytes past the chunk"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/m.pcd"));
}

template <class Message>
std::string serialized(const Message& m) {
  std::string bytes(ros::serialization::serializationLength(m), '\0');
  ros::serialization::OStream out(reinterpret_cast<std::uint8_t*>(&bytes[0]), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

template <class Check>
::testing::AssertionResult refuses(Check check, const std::string& bytes, const std::string& expect) {
  try {
    check(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    return ::testing::AssertionFailure() << "accepted";
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find(expect) == std::string::npos) return ::testing::AssertionFailure() << e.what();
    return ::testing::AssertionSuccess();
  }
}

TEST(SerializedCheck, LengthsPastTheMessageAreRefusedNamingTheField) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "rslidar";
  cloud.fields.resize(3);
  cloud.fields[0].name = "x";
  cloud.data.assign(48, 7);
  const std::string c = serialized(cloud);
  ros1::check_serialized_cloud(reinterpret_cast<const std::uint8_t*>(c.data()), c.size());
  const std::size_t fields_at = 12 + 4 + 7 + 8, data_at = c.size() - 1 - 48 - 4;
  std::string b = c;
  put_u32(b, data_at, 0xffffffffu);
  EXPECT_TRUE(refuses(ros1::check_serialized_cloud, b, "data needs 4294967295 bytes at byte"));
  b = c;
  put_u32(b, fields_at, 0xffffffffu);
  EXPECT_TRUE(refuses(ros1::check_serialized_cloud, b, "fields[]."));
  EXPECT_TRUE(refuses(ros1::check_serialized_cloud, c + "x", "the message is not of that type"));
  EXPECT_TRUE(refuses(ros1::check_serialized_cloud, c.substr(0, 10), "header.seq and stamp needs 12 bytes"));

  nav_msgs::Odometry odom;
  odom.child_frame_id = "base_link";
  const std::string o = serialized(odom);
  ros1::check_serialized_odometry(reinterpret_cast<const std::uint8_t*>(o.data()), o.size());
  EXPECT_TRUE(refuses(ros1::check_serialized_odometry, o.substr(0, o.size() - 1), "pose and twist with covariance"));

  const std::string imu = serialized(sensor_msgs::Imu());
  ros1::check_serialized_imu(reinterpret_cast<const std::uint8_t*>(imu.data()), imu.size());
  EXPECT_TRUE(refuses(ros1::check_serialized_imu, imu.substr(0, 100), "orientation, rates"));

  tf2_msgs::TFMessage tf;
  tf.transforms.resize(2);
  const std::string t = serialized(tf);
  ros1::check_serialized_tf(reinterpret_cast<const std::uint8_t*>(t.data()), t.size());
  b = t;
  put_u32(b, 0, 1u << 30);  // a billion transforms: the bytes run out, not the memory
  EXPECT_TRUE(refuses(ros1::check_serialized_tf, b, "needs"));
}

}  // namespace
}  // namespace esoc::test
