// A CDR message as a rosbag2 holds it: the first byte picks PointCloud2,
// Odometry, Imu or TFMessage; the rest is the message. Decoded
// (ros2/messages) and converted as the rosbag2 source does: the cloud's
// points and times, the poses checked.
#include <exception>
#include <vector>

#include "io/cloud_layout.hpp"
#include "io/recorded_poses.hpp"
#include "ros2/messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using namespace esoc;
  using namespace esoc::ros2;
  const std::vector<std::uint8_t> m(data + 1, data + size);  // its own buffer: reads past it are caught
  ros2::Header h;
  try {
    switch (data[0] % 4) {
      case 0: {
        const Cloud c = decode_cloud(m.data(), m.size(), h);
        std::vector<float> xyz, times;
        decode_xyz(c.layout, c.data, c.size, xyz);
        decode_point_times(c.layout, c.data, h.seconds(), times);
        break;
      }
      case 1: {
        const PoseValues p = decode_odometry(m.data(), m.size(), h).pose;
        checked_pose(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw, "position", "orientation");
        break;
      }
      case 2: {
        const PoseValues q = decode_imu(m.data(), m.size(), h).orientation;
        checked_rotation(q.qx, q.qy, q.qz, q.qw, "orientation");
        break;
      }
      default:
        for (const Transform& t : decode_tf(m.data(), m.size(), h)) {
          const PoseValues& p = t.transform;
          checked_pose(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw, "translation", "rotation");
        }
    }
  } catch (const std::exception&) {
  }
  return 0;
}
