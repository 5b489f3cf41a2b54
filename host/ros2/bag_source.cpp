#include "ros2/bag_source.hpp"

#include <stdexcept>

#include "io/cloud_layout.hpp"
#include "io/interrupt.hpp"
#include "io/recorded_poses.hpp"
#include "ros2/messages.hpp"
#include "ros2/recording.hpp"

namespace esoc::ros2 {
namespace {

Pose3 pose_of(const PoseValues& p, const char* position, const char* rotation) {
  return checked_pose(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw, position, rotation);
}

}  // namespace

struct BagSource::Impl {
  explicit Impl(const RecordingOptions& o) : options(o), recording(o.path) {}

  RecordingOptions options;
  Recording recording;
  std::size_t limit = 0;
  std::string cloud_topic, odom_topic, imu_topic, tf_topic;
  std::optional<RecordedPoses> poses;
  RecordingCounts counts;
  std::size_t yielded = 0;
  double last_stamp = 0;

  // "FILE: TOPIC message N (stamp S)".
  std::string name(const std::string& topic, std::size_t index, const Header& h) const {
    return recording.file() + ": " + message_name(topic, index, h.sec, h.nanosec);
  }

  void require_cdr(const std::string& topic) const {
    if (!topic.empty() && recording.encoding(topic) != "cdr")
      throw std::runtime_error(options.path + ": topic " + topic + " is encoded as \"" + recording.encoding(topic) +
                               "\", expected cdr");
  }

  // One pass over the odometry, IMU and transform topics.
  void read_tracks() {
    std::set<std::string> topics;
    for (const std::string* t : {&odom_topic, &imu_topic, &tf_topic})
      if (!t->empty()) topics.insert(*t);
    if (topics.empty()) return;
    recording.start(topics);
    RecordedPoses& p = *poses;
    std::size_t tf_index = 0;
    for (StoredMessage m; recording.next(m);) {
      const std::string& topic = *m.topic;
      Header h;
      const std::size_t index = topic == odom_topic ? counts.odometry : topic == imu_topic ? counts.imu : tf_index;
      try {
        if (topic == tf_topic) {
          for (const Transform& t : decode_tf(m.data, m.size, h)) {
            h = t.header;
            p.frames.add(t.header.frame_id, t.child_frame_id,
                         pose_of(t.transform, "transform.translation", "transform.rotation"));
          }
          ++tf_index;
          continue;
        }
        Pose3 pose;
        if (topic == odom_topic) {
          const Odometry o = decode_odometry(m.data, m.size, h);
          pose = pose_of(o.pose, "pose.pose.position", "pose.pose.orientation");
          if (counts.odometry == 0) p.base_frame = o.child_frame_id;
        } else {
          const Imu i = decode_imu(m.data, m.size, h);
          pose = checked_rotation(i.orientation.qx, i.orientation.qy, i.orientation.qz, i.orientation.qw, "orientation");
        }
        PoseTrack& track = topic == odom_topic ? p.odometry : p.imu;
        if (!track.add(h.seconds(), pose))
          throw std::invalid_argument("its stamp is not after the previous message's (" +
                                      std::to_string(track.last_time()) + " s): stamps must increase");
        ++(topic == odom_topic ? counts.odometry : counts.imu);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(name(topic, index, h) + ": " + e.what());
      }
    }
  }
};

BagSource::BagSource(const RecordingOptions& options, std::size_t limit) : impl_(std::make_unique<Impl>(options)) {
  Impl& s = *impl_;
  s.limit = limit;
  const TopicTypes& topics = s.recording.topics();
  s.cloud_topic = pick_topic(topics, options.cloud_topic, kCloudType, "--cloud-topic", false, false, options.path);
  s.odom_topic =
      pick_topic(topics, options.odom_topic, kOdometryType, "--odom-topic", options.poses_optional, true, options.path);
  if (!options.imu_topic.empty())
    s.imu_topic = pick_topic(topics, options.imu_topic, kImuType, "--imu-topic", false, false, options.path);
  // The mount from the static transforms; a recording without them may
  // still have it on /tf (a driver that publishes it there, or a bag
  // recorded without /tf_static).
  for (const char* tf : {"/tf_static", "/tf"})
    if (s.tf_topic.empty() && topics.count(tf) && topics.at(tf) == kTfType) s.tf_topic = tf;
  for (const std::string* t : {&s.cloud_topic, &s.odom_topic, &s.imu_topic, &s.tf_topic}) s.require_cdr(*t);
  s.poses.emplace(options.mount, !s.odom_topic.empty(), !s.imu_topic.empty(), s.tf_topic.empty() ? "/tf_static" : s.tf_topic);
  s.read_tracks();
  rewind();
}

BagSource::~BagSource() = default;

void BagSource::limit_to(std::size_t limit) { impl_->limit = limit; }

void BagSource::rewind() {
  Impl& s = *impl_;
  s.recording.start({s.cloud_topic});
  s.counts.clouds = s.counts.unbracketed = s.yielded = 0;
  s.last_stamp = 0;
}

std::string BagSource::describe() const {
  const Impl& s = *impl_;
  std::string d = "rosbag2, " + std::to_string(s.counts.clouds) + " clouds on " + s.cloud_topic;
  if (s.odom_topic.empty()) d += ", no odometry";
  else d += ", " + std::to_string(s.counts.odometry) + " odometry on " + s.odom_topic;
  if (!s.imu_topic.empty()) d += ", " + std::to_string(s.counts.imu) + " IMU on " + s.imu_topic;
  if (!s.poses->mount_from().empty()) d += "; mount: " + s.poses->mount_from();
  d += "; skipped (no odometry on both sides) " + std::to_string(s.counts.unbracketed);
  return d;
}

std::vector<std::pair<std::string, std::size_t>> BagSource::skipped() const {
  return {{"no_odometry_on_both_sides", impl_->counts.unbracketed}};
}

std::optional<std::size_t> BagSource::size() const {
  const auto n = impl_->recording.count(impl_->cloud_topic);
  if (!n) return std::nullopt;
  return impl_->limit ? std::min(*n, impl_->limit) : *n;
}

bool BagSource::next(Scan& scan) {
  throw_if_interrupted();
  Impl& s = *impl_;
  for (StoredMessage m; !(s.limit && s.yielded == s.limit) && s.recording.next(m);) {
    const std::size_t index = s.counts.clouds++;
    Header h;
    std::string name;
    try {
      const Cloud cloud = decode_cloud(m.data, m.size, h);
      name = message_name(s.cloud_topic, index, h.sec, h.nanosec);
      const double t = h.seconds();
      if (index > 0 && !(t > s.last_stamp))
        throw std::invalid_argument("its stamp is not after the previous cloud's (" + std::to_string(s.last_stamp) +
                                    " s): stamps must increase");
      s.last_stamp = t;
      decode_xyz(cloud.layout, cloud.data, cloud.size, scan.xyz);
      decode_point_times(cloud.layout, cloud.data, t, scan.point_times);
      scan.pose = s.poses->at(t, h.frame_id, s.name(s.cloud_topic, index, h));
      if (!scan.pose && s.poses->has_odometry()) {
        ++s.counts.unbracketed;
        continue;
      }
      scan.time = t;
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(s.name(s.cloud_topic, index, h) + ": " + e.what());
    }
    scan.index = s.yielded++;
    scan.has_time = true;
    scan.name = name;
    return true;
  }
  return false;
}

const RecordingCounts& BagSource::counts() const { return impl_->counts; }
const std::string& BagSource::cloud_topic() const { return impl_->cloud_topic; }
const std::string& BagSource::odom_topic() const { return impl_->odom_topic; }

}  // namespace esoc::ros2
