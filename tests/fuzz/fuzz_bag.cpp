// ROS 1 bags through BagSource, as `esoc-lam map --bag X.bag` reads them:
// rosbag_storage parses the records (chunks plain, bz2 or lz4), then the
// topics are picked and the odometry, IMU, /tf_static and cloud messages
// decoded. The first byte picks the options (bit 0: poses optional, 1: an
// IMU topic, 2: a given mount, 3: a given cloud topic); the rest is the bag.
#include <rosbag/bag.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <string>

#include "bag_source.hpp"
#include "fuzz_input.hpp"

// rosbag loads its encryption plugin (pluginlib: a package crawl and a
// dlopen) for every Bag and unloads it with the last one: 21 inputs a
// second here. A bag kept open for the whole run keeps the plugin loaded
// (about 450 a second; the crawl stays, 1.8 ms a Bag under ASan).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::string path = esoc::fuzz::scratch_dir() + "/esoc-fuzz-keep-" + std::to_string(::getpid()) + ".bag";
  static rosbag::Bag keep(path, rosbag::bagmode::Write);
  std::remove(path.c_str());  // open until the process ends, then gone
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  esoc::ros1::BagOptions options;
  options.path = esoc::fuzz::input_file(".bag", data + 1, size - 1);
  options.poses_optional = data[0] & 1;
  if (data[0] & 2) options.imu_topic = "/imu";
  if (data[0] & 4) options.mount = esoc::Pose3::Identity();
  if (data[0] & 8) options.cloud_topic = "/rslidar_points";
  try {
    esoc::ros1::BagSource bag(options);
    esoc::Scan scan;
    while (bag.next(scan)) {
    }
  } catch (const std::exception&) {
  }
  return 0;
}
