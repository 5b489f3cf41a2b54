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

bool LivePairing::add_scan(PendingScan scan) {
  ++counts_.received;
  if (last_stamp_ && scan.stamp < *last_stamp_ - kTimeResetS) reset();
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
  return add_to(odometry_, counts_.odometry_out_of_order, stamp, base);
}

bool LivePairing::add_imu(double stamp, const Pose3& orientation) {
  return add_to(imu_, counts_.imu_out_of_order, stamp, orientation);
}

bool LivePairing::add_to(PoseTrack& track, std::size_t& refused, double stamp, const Pose3& pose) {
  if (!track.empty() && stamp < track.last_time() - kTimeResetS) reset();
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
