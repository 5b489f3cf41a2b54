// ROS 1 bags through BagSource, as `esoc-lam map --bag X.bag` reads them:
// rosbag_storage parses the records (chunks plain, bz2 or lz4), then the
// topics are picked and the odometry, IMU, /tf_static and cloud messages
// decoded. The first byte picks the options (bit 0: poses optional, 1: an
// IMU topic, 2: a given mount, 3: a given cloud topic); the rest is the bag.
#include <rosbag/bag.h>

#include <exception>

#include "ros/bag_source.hpp"
#include "fuzz_input.hpp"

// One rosbag::Bag reopened for every input: a new one looks rosbag's
// encryption plugins up (a package crawl, 41 % of the time here) and
// allocates and frees a 4 MB LZ4 buffer (23 %). BagSource closes it on
// every path (BagSource.AReusedRosbagBagReadsEachBagAsANewOneDoes).
namespace {
rosbag::Bag& reused_bag() {
  static rosbag::Bag bag;
  return bag;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  esoc::ros1::BagOptions options;
  options.path = esoc::fuzz::input_file(".bag", data + 1, size - 1);
  options.poses_optional = data[0] & 1;
  if (data[0] & 2) options.imu_topic = "/imu";
  if (data[0] & 4) options.mount = esoc::Pose3::Identity();
  if (data[0] & 8) options.cloud_topic = "/rslidar_points";
  try {
    esoc::ros1::BagSource bag(options, 0, &reused_bag());
    esoc::Scan scan;
    while (bag.next(scan)) {
    }
  } catch (const std::exception&) {
  }
  return 0;
}
