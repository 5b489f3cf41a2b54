#include "ros/bag_source.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <boost/make_shared.hpp>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "ros/bag_check.hpp"
#include "io/interrupt.hpp"
#include "io/recorded_poses.hpp"
#include "io/recorded_topics.hpp"
#include "ros/ros_messages.hpp"
#include "ros/serialized_check.hpp"
#include "ros/serialized_message.hpp"

namespace esoc::ros1 {
namespace {

const char* const kCloudType = "sensor_msgs/PointCloud2";
const char* const kOdomType = "nav_msgs/Odometry";
const char* const kImuType = "sensor_msgs/Imu";

// topic -> type of every connection in the bag.
TopicTypes topics_of(rosbag::Bag& bag) {
  TopicTypes topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) topics[c->topic] = c->datatype;
  return topics;
}

// The message's type and lengths checked (serialized_check), then
// deserialized; `bytes` holds its serialized form (reused between calls).
template <class Message>
boost::shared_ptr<Message> instantiate(const rosbag::MessageInstance& m, std::size_t index,
                                       void (*check)(const std::uint8_t*, std::size_t),
                                       std::vector<std::uint8_t>& bytes) {
  const std::string type = ros::message_traits::DataType<Message>::value();
  const std::string md5 = ros::message_traits::MD5Sum<Message>::value();
  if (m.getDataType() != type || (m.getMD5Sum() != "*" && m.getMD5Sum() != md5))
    throw std::runtime_error(message_name(m.getTopic(), index, m.getTime()) + ": type " + m.getDataType() + " (" +
                             m.getMD5Sum() + "), expected " + type + " (" + md5 + ")");
  bytes.resize(m.size());
  ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(out);
  try {
    return boost::make_shared<Message>(deserialize_checked<Message>(bytes, check));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(message_name(m.getTopic(), index, m.getTime()) + ": " + e.what());
  }
}

// Reads a stream of stamped poses into `track`; throws naming the message.
template <class Message, class PoseOf>
std::size_t read_track(rosbag::Bag& bag, const std::string& topic, PoseTrack& track, std::string* child_frame,
                       void (*check)(const std::uint8_t*, std::size_t), PoseOf pose_of_message) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::size_t index = 0;
  std::vector<std::uint8_t> bytes;
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = instantiate<Message>(m, index, check, bytes);
    const std::string name = message_name(topic, index, msg->header.stamp);
    Pose3 pose;
    try {
      pose = pose_of_message(*msg);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(name + ": " + e.what());
    }
    if (!track.add(msg->header.stamp.toSec(), pose))
      throw std::runtime_error(name + ": its stamp is not after the previous message's (" +
                               std::to_string(track.last_time()) + " s): stamps must increase");
    if constexpr (std::is_same_v<Message, nav_msgs::Odometry>)
      if (index == 0) *child_frame = msg->child_frame_id;
    ++index;
  }
  return index;
}

}  // namespace

struct BagSource::Impl {
  explicit Impl(rosbag::Bag* reuse)
      : own(reuse ? nullptr : std::make_unique<rosbag::Bag>()), bag(reuse ? *reuse : *own) {}
  ~Impl() {
    at = rosbag::View::iterator();  // the views first: they point into the bag
    clouds.reset();
    bag.close();
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  BagOptions options;
  std::size_t limit = 0;
  std::unique_ptr<rosbag::Bag> own;
  rosbag::Bag& bag;
  std::string cloud_topic, odom_topic, imu_topic;
  std::optional<RecordedPoses> poses;
  BagCounts counts;
  std::unique_ptr<rosbag::View> clouds;
  rosbag::View::iterator at;
  std::size_t yielded = 0;
  double last_stamp = 0;
  std::vector<std::uint8_t> bytes;  // the cloud message being read
};

BagSource::BagSource(const BagOptions& options, std::size_t limit, rosbag::Bag* reuse)
    : impl_(std::make_unique<Impl>(reuse)) {
  Impl& s = *impl_;
  s.options = options;
  s.limit = limit;
  check_bag(options.path);  // before rosbag, which trusts the file's lengths
  try {
    s.bag.open(options.path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(options.path + ": not a readable ROS bag: " + e.what());
  }
  const auto topics = topics_of(s.bag);
  s.cloud_topic = pick_topic(topics, options.cloud_topic, kCloudType, "--cloud-topic", false, false, options.path);
  s.odom_topic =
      pick_topic(topics, options.odom_topic, kOdomType, "--odom-topic", options.poses_optional, true, options.path);
  if (!options.imu_topic.empty())
    s.imu_topic = pick_topic(topics, options.imu_topic, kImuType, "--imu-topic", false, false, options.path);
  s.poses.emplace(options.mount, !s.odom_topic.empty(), !s.imu_topic.empty(), "/tf_static");
  RecordedPoses& poses = *s.poses;
  if (!s.odom_topic.empty())
    s.counts.odometry =
        read_track<nav_msgs::Odometry>(s.bag, s.odom_topic, poses.odometry, &poses.base_frame,
                                       check_serialized_odometry,
                                       [](const nav_msgs::Odometry& o) { return pose_of(o.pose.pose); });
  if (!s.imu_topic.empty())
    s.counts.imu = read_track<sensor_msgs::Imu>(s.bag, s.imu_topic, poses.imu, nullptr, check_serialized_imu,
                                                [](const sensor_msgs::Imu& m) { return orientation_of(m); });
  if (topics.count("/tf_static")) {
    rosbag::View view(s.bag, rosbag::TopicQuery("/tf_static"));
    std::size_t index = 0;
    std::vector<std::uint8_t> bytes;
    for (const rosbag::MessageInstance& m : view) {
      const auto msg = instantiate<tf2_msgs::TFMessage>(m, index, check_serialized_tf, bytes);
      for (const auto& t : msg->transforms) {
        try {
          poses.frames.add(t.header.frame_id, t.child_frame_id, pose_of(t.transform));
        } catch (const std::invalid_argument& e) {
          throw std::runtime_error(message_name("/tf_static", index, t.header.stamp) + ": " + e.what());
        }
      }
      ++index;
    }
  }
  s.clouds = std::make_unique<rosbag::View>(s.bag, rosbag::TopicQuery(s.cloud_topic));
  s.at = s.clouds->begin();
}

BagSource::~BagSource() = default;

void BagSource::limit_to(std::size_t limit) { impl_->limit = limit; }

void BagSource::rewind() {
  Impl& s = *impl_;
  s.at = s.clouds->begin();
  s.counts.clouds = s.counts.unbracketed = s.yielded = 0;
  s.last_stamp = 0;
}

std::string BagSource::describe() const {
  return description("bag", impl_->imu_topic, impl_->poses->mount_from());
}

std::optional<std::size_t> BagSource::size() const {
  const std::size_t n = impl_->clouds->size();
  return impl_->limit ? std::min(n, impl_->limit) : n;
}

bool BagSource::next(Scan& scan) {
  throw_if_interrupted();
  Impl& s = *impl_;
  while (s.at != s.clouds->end() && !(s.limit && s.yielded == s.limit)) {
    const rosbag::MessageInstance& m = *s.at;
    const std::size_t index = s.counts.clouds++;
    const auto cloud = instantiate<sensor_msgs::PointCloud2>(m, index, check_serialized_cloud, s.bytes);
    ++s.at;
    const std::string name = message_name(s.cloud_topic, index, cloud->header.stamp);
    const double t = cloud->header.stamp.toSec();
    if (index > 0 && !(t > s.last_stamp))
      throw std::runtime_error(name + ": its stamp is not after the previous cloud's (" +
                               std::to_string(s.last_stamp) + " s): stamps must increase");
    s.last_stamp = t;
    try {
      decode_cloud(*cloud, scan.xyz, &scan.point_times);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(name + ": " + e.what());
    }
    scan.pose = s.poses->at(t, cloud->header.frame_id, name);
    if (!scan.pose && s.poses->has_odometry()) {
      ++s.counts.unbracketed;
      continue;
    }
    scan.index = s.yielded++;
    scan.time = t;
    scan.has_time = true;
    scan.name = name;
    return true;
  }
  return false;
}

const BagCounts& BagSource::counts() const { return impl_->counts; }
const std::string& BagSource::cloud_topic() const { return impl_->cloud_topic; }
const std::string& BagSource::odom_topic() const { return impl_->odom_topic; }

}  // namespace esoc::ros1
