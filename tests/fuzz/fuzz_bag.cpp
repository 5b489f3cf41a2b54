// ROS 1 bags through BagSource, as `esoc-lam map --input X.bag` reads them:
// rosbag_storage parses the records (chunks plain, bz2 or lz4), then the
// topics are picked and the odometry, IMU, /tf_static and cloud messages
// decoded. The first byte picks the options (bit 0: poses optional, 1: an
// IMU topic, 2: a given mount, 3: a given cloud topic); the rest is the bag.
#include <rosbag/bag.h>
#include <unistd.h>

#include <exception>
#include <string>

#include "bag_source.hpp"
#include "fuzz_input.hpp"

// rosbag loads its encryption plugin (pluginlib: an XML scan and a dlopen)
// for every Bag and unloads it with the last one: 20 ms an input. A bag
// kept open for the whole run keeps the plugin loaded, which is what a
// long-running reader does too.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static rosbag::Bag keep("/dev/shm/esoc-fuzz-keep-" + std::to_string(::getpid()) + ".bag", rosbag::bagmode::Write);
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
