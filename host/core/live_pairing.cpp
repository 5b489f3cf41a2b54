#include "core/live_pairing.hpp"

namespace esoc {
namespace {

enum class Pairing { Ready, Wait, Never };

// Whether `track` gives a pose at `t` now, may later, or never will.
Pairing pair(const PoseTrack& track, double t, std::optional<Pose3>& pose) {
  pose = track.at(t);
  if (pose) return Pairing::Ready;
  if (!track.empty() && t < track.first_time()) return Pairing::Never;
  return Pairing::Wait;
}

}  // namespace

LivePairing::LivePairing(std::size_t queue_size, double max_wait_s, bool odometry, bool imu)
    : queue_size_(queue_size < 1 ? 1 : queue_size), max_wait_s_(max_wait_s), need_odometry_(odometry),
      need_imu_(imu) {}

void LivePairing::reset() {
  ++counts_.time_resets;
  counts_.dropped_reset += queue_.size();
  queue_.clear();
  odometry_ = PoseTrack{};
  imu_ = PoseTrack{};
  last_stamp_.reset();
}

void LivePairing::on_time() {
  counts_.stale += held_scans_.size();
  for (const HeldPose& h : held_poses_) ++(h.stream == Stream::Odometry ? counts_.odometry_stale : counts_.imu_stale);
  held_scans_.clear();
  held_poses_.clear();
}

bool LivePairing::held_one_more() {
  if (held_scans_.size() + held_poses_.size() < kResetAfter) return false;
  reset();
  const std::vector<HeldPose> poses = std::move(held_poses_);
  std::vector<PendingScan> scans = std::move(held_scans_);
  held_poses_.clear();
  held_scans_.clear();
  for (const HeldPose& h : poses) {
    const bool odometry = h.stream == Stream::Odometry;
    add_to(odometry ? odometry_ : imu_, h.stream, odometry ? counts_.odometry_out_of_order : counts_.imu_out_of_order,
           h.stamp, h.pose);
  }
  for (PendingScan& s : scans) queue_scan(std::move(s));
  return true;
}

bool LivePairing::add_scan(PendingScan scan) {
  ++counts_.received;
  if (last_stamp_ && scan.stamp < *last_stamp_ - kTimeResetS) {
    held_scans_.push_back(std::move(scan));
    held_one_more();
    return true;
  }
  on_time();
  return queue_scan(std::move(scan));
}

bool LivePairing::queue_scan(PendingScan scan) {
  if (last_stamp_ && !(scan.stamp > *last_stamp_)) {
    ++counts_.out_of_order;
    return false;
  }
  last_stamp_ = scan.stamp;
  if (queue_.size() == queue_size_) {
    queue_.pop_front();
    ++counts_.dropped_queue;
  }
  queue_.push_back(std::move(scan));
  return true;
}

bool LivePairing::add_odometry(double stamp, const Pose3& base) {
  return add_to(odometry_, Stream::Odometry, counts_.odometry_out_of_order, stamp, base);
}

bool LivePairing::add_imu(double stamp, const Pose3& orientation) {
  return add_to(imu_, Stream::Imu, counts_.imu_out_of_order, stamp, orientation);
}

bool LivePairing::add_to(PoseTrack& track, Stream stream, std::size_t& refused, double stamp, const Pose3& pose) {
  if (!track.empty() && stamp < track.last_time() - kTimeResetS) {
    held_poses_.push_back({stream, stamp, pose});
    held_one_more();
    return true;
  }
  on_time();
  if (!track.add(stamp, pose)) {
    ++refused;
    return false;
  }
  track.forget_before(stamp - kHistoryS);
  return true;
}

std::optional<PendingScan> LivePairing::next(double now) {
  while (!queue_.empty()) {
    PendingScan& scan = queue_.front();
    if (!need_odometry_) {
      PendingScan out = std::move(scan);
      queue_.pop_front();
      return out;
    }
    std::optional<Pose3> base, heading;
    Pairing p = pair(odometry_, scan.stamp, base);
    if (p == Pairing::Ready && need_imu_) p = pair(imu_, scan.stamp, heading);
    if (p == Pairing::Wait && now - scan.arrived <= max_wait_s_) return std::nullopt;
    if (p != Pairing::Ready) {
      ++counts_.unbracketed;
      queue_.pop_front();
      continue;
    }
    PendingScan out = std::move(scan);
    queue_.pop_front();
    out.pose = heading ? with_yaw(*base, planar(*heading).yaw) : *base;
    odometry_.forget_before(out.stamp);
    imu_.forget_before(out.stamp);
    return out;
  }
  return std::nullopt;
}

}  // namespace esoc
