#include "ros2/bag_source.hpp"

#include <deque>
#include <stdexcept>

#include "io/cloud_layout.hpp"
#include "io/interrupt.hpp"
#include "io/recorded_poses.hpp"
#include "ros2/messages.hpp"
#include "ros2/recording.hpp"

namespace esoc::ros2 {
namespace {

// Clouds read ahead of the odometry that poses them, at most: beyond, the
// tracks are read in a pass of their own first (a recording whose odometry
// or mount comes long after its clouds).
constexpr std::size_t kMostAhead = 64;

Pose3 pose_of(const PoseValues& p, const char* position, const char* rotation) {
  return checked_pose(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw, position, rotation);
}

}  // namespace

// One pass over the recording reads the clouds and the messages that pose
// them together, so that each chunk is decompressed once: a cloud waits in
// `ahead` until the odometry (and IMU) has passed its stamp and its mount is
// known, then is posed exactly as with every message read first.
struct BagSource::Impl {
  explicit Impl(const RecordingOptions& o) : options(o), recording(o.path) {}

  struct Ahead {
    Scan scan;
    std::string frame;
    Header header;
    std::size_t index;
    const std::string* file;  // the recording's file it came from (a later one may be read by now)
  };

  RecordingOptions options;
  Recording recording;
  std::size_t limit = 0;
  std::string cloud_topic, odom_topic, imu_topic, tf_topic;
  std::optional<RecordedPoses> poses;
  bool tracks_complete = false;  // every posing message read: clouds alone are read
  bool at_end = false;           // this pass has read its last message
  RecordingCounts counts;
  std::size_t tf_index = 0, decided = 0, yielded = 0;
  double last_stamp = 0, decided_stamp = 0;
  std::deque<Ahead> ahead;

  // "FILE: TOPIC message N (stamp S)", of the message just read.
  std::string name(const std::string& topic, std::size_t index, const Header& h) const {
    return recording.file() + ": " + message_name(topic, index, h.sec, h.nanosec);
  }

  void require_cdr(const std::string& topic) const {
    if (!topic.empty() && recording.encoding(topic) != "cdr")
      throw std::runtime_error(options.path + ": topic " + topic + " is encoded as \"" + recording.encoding(topic) +
                               "\", expected cdr");
  }

  std::set<std::string> track_topics() const {
    std::set<std::string> topics;
    for (const std::string* t : {&odom_topic, &imu_topic, &tf_topic})
      if (!t->empty()) topics.insert(*t);
    return topics;
  }

  void reset_tracks() {
    poses.emplace(options.mount, !odom_topic.empty(), !imu_topic.empty(), tf_topic.empty() ? "/tf_static" : tf_topic);
    counts.odometry = counts.imu = tf_index = 0;
    tracks_complete = false;
  }

  // An odometry, IMU or transform message into the tracks and frames.
  void add_track_message(const StoredMessage& m) {
    const std::string& topic = *m.topic;
    Header h;
    const std::size_t index = topic == odom_topic ? counts.odometry : topic == imu_topic ? counts.imu : tf_index;
    try {
      if (topic == tf_topic) {
        for (const Transform& t : decode_tf(m.data, m.size, h)) {
          h = t.header;
          poses->frames.add(t.header.frame_id, t.child_frame_id,
                            pose_of(t.transform, "transform.translation", "transform.rotation"));
        }
        ++tf_index;
        return;
      }
      Pose3 pose;
      if (topic == odom_topic) {
        const Odometry o = decode_odometry(m.data, m.size, h);
        pose = pose_of(o.pose, "pose.pose.position", "pose.pose.orientation");
        if (counts.odometry == 0) poses->base_frame = o.child_frame_id;
      } else {
        const PoseValues q = decode_imu(m.data, m.size, h).orientation;
        pose = checked_rotation(q.qx, q.qy, q.qz, q.qw, "orientation");
      }
      PoseTrack& track = topic == odom_topic ? poses->odometry : poses->imu;
      if (!track.add(h.seconds(), pose))
        throw std::invalid_argument("its stamp is not after the previous message's (" +
                                    std::to_string(track.last_time()) + " s): stamps must increase");
      ++(topic == odom_topic ? counts.odometry : counts.imu);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(name(topic, index, h) + ": " + e.what());
    }
  }

  // Every posing message, in a pass of its own.
  void read_tracks() {
    reset_tracks();
    if (!track_topics().empty()) {
      recording.start(track_topics());
      for (StoredMessage m; recording.next(m);) add_track_message(m);
    }
    tracks_complete = true;
  }

  // A pass from the first cloud (clouds alone when the tracks are complete).
  void start_pass() {
    ahead.clear();
    at_end = false;
    counts.clouds = counts.unbracketed = decided = yielded = 0;
    last_stamp = decided_stamp = 0;
    if (!tracks_complete) reset_tracks();
    std::set<std::string> topics = tracks_complete ? std::set<std::string>{} : track_topics();
    topics.insert(cloud_topic);
    recording.start(topics);
  }

  // The next message of the pass: a cloud read ahead, or a posing message
  // added. False at the pass's end.
  bool pull() {
    StoredMessage m;
    if (!recording.next(m)) {
      at_end = true;
      tracks_complete = true;
      return false;
    }
    if (*m.topic != cloud_topic) {
      add_track_message(m);
      return true;
    }
    const std::size_t index = counts.clouds++;
    Ahead a;
    a.index = index;
    a.file = &recording.file();
    try {
      const Cloud cloud = decode_cloud(m.data, m.size, a.header);
      const double t = a.header.seconds();
      if (index > 0 && !(t > last_stamp))
        throw std::invalid_argument("its stamp is not after the previous cloud's (" + std::to_string(last_stamp) +
                                    " s): stamps must increase");
      last_stamp = t;
      decode_xyz(cloud.layout, cloud.data, cloud.size, a.scan.xyz);
      decode_point_times(cloud.layout, cloud.data, t, a.scan.point_times);
      a.scan.time = t;
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(name(cloud_topic, index, a.header) + ": " + e.what());
    }
    a.frame = a.header.frame_id;
    ahead.push_back(std::move(a));
    return true;
  }

  // Whether every message that decides the cloud's pose has been read.
  bool decidable(const Ahead& a) const {
    if (at_end || tracks_complete || !poses->has_odometry()) return true;
    const double t = a.scan.time;
    const auto passed = [t](const PoseTrack& track) {
      return !track.empty() && (track.last_time() >= t || t < track.first_time());
    };
    if (!passed(poses->odometry) || (poses->has_imu() && !passed(poses->imu))) return false;
    return poses->mount_known(a.frame);
  }

  // Too far ahead: the tracks in a pass of their own, then this pass again
  // from the first cloud not yet decided.
  void read_tracks_first() {
    const std::size_t skip = decided;
    const double stamp = decided_stamp;
    const std::size_t unbracketed = counts.unbracketed;
    read_tracks();
    ahead.clear();
    at_end = false;
    recording.start({cloud_topic});
    for (std::size_t i = 0; i < skip; ++i) {
      StoredMessage m;
      recording.next(m);
    }
    counts.clouds = skip;
    counts.unbracketed = unbracketed;
    last_stamp = stamp;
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
  s.start_pass();
}

BagSource::~BagSource() = default;

void BagSource::limit_to(std::size_t limit) { impl_->limit = limit; }

void BagSource::rewind() { impl_->start_pass(); }

std::string BagSource::describe() const {
  return description("rosbag2", impl_->imu_topic, impl_->poses->mount_from());
}

std::optional<std::size_t> BagSource::size() const {
  const auto n = impl_->recording.count(impl_->cloud_topic);
  if (!n) return std::nullopt;
  return impl_->limit ? std::min(*n, impl_->limit) : *n;
}

bool BagSource::next(Scan& scan) {
  throw_if_interrupted();
  Impl& s = *impl_;
  while (!(s.limit && s.yielded == s.limit)) {
    while ((s.ahead.empty() || !s.decidable(s.ahead.front())) && !s.at_end) {
      if (s.ahead.size() > kMostAhead) s.read_tracks_first();
      s.pull();
    }
    if (s.ahead.empty()) return false;
    Impl::Ahead& a = s.ahead.front();
    ++s.decided;
    s.decided_stamp = a.scan.time;
    const std::string name = message_name(s.cloud_topic, a.index, a.header.sec, a.header.nanosec);
    std::optional<Pose3> pose = s.poses->at(a.scan.time, a.frame, *a.file + ": " + name);
    if (!pose && s.poses->has_odometry()) {
      ++s.counts.unbracketed;
      s.ahead.pop_front();
      continue;
    }
    scan.xyz = std::move(a.scan.xyz);
    scan.point_times = std::move(a.scan.point_times);
    scan.pose = pose;
    scan.time = a.scan.time;
    scan.has_time = true;
    scan.index = s.yielded++;
    scan.name = name;
    s.ahead.pop_front();
    return true;
  }
  return false;
}

const RecordingCounts& BagSource::counts() const { return impl_->counts; }
const std::string& BagSource::cloud_topic() const { return impl_->cloud_topic; }
const std::string& BagSource::odom_topic() const { return impl_->odom_topic; }

}  // namespace esoc::ros2
