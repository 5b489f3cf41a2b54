// Live scans paired with the odometry around their stamps. A scan arrives
// before the odometry message after its stamp, so it waits in a bounded
// queue until that message comes (or `max_wait_s` passes: then it is
// skipped and counted); when scans arrive faster than they are mapped the
// oldest is dropped and counted, never buffered without limit. The
// odometry (and IMU) history kept is bounded too. A stamp more than a
// second before its stream's newest is held: a few such messages in a row
// are the clock going back (a bag played again, a simulation reset), and
// the queue and the histories are cleared (counted) and pairing starts
// again from them; one alone, followed by a message on the clock that
// was, is stale (counted, skipped; nothing cleared). A smaller step back is
// a message out of order (refused, counted). Every scan added ends in one
// count, or is still queued or held. No ROS here: the node feeds it, the
// tests drive it with made-up clocks.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/pose_track.hpp"

namespace esoc {

struct PendingScan {
  double stamp = 0;    // the scan's own clock (its header)
  double arrived = 0;  // the receiver's clock, seconds
  std::vector<float> xyz;
  std::vector<float> point_times;  // each point's from `stamp` (s), when the cloud has them
  std::string name;    // for log lines
  std::string frame;   // the LiDAR's frame (for its mount)
  std::optional<Pose3> pose;  // the odometry's, once paired (base_link in odom)
};

struct PairingCounts {
  std::size_t received = 0;
  std::size_t dropped_queue = 0;   // the oldest, pushed out by a newer scan
  std::size_t unbracketed = 0;     // no odometry (or IMU) on both sides in time
  std::size_t out_of_order = 0;    // a stamp not after the previous scan's
  std::size_t stale = 0;           // stamped more than a second back, alone: skipped
  std::size_t time_resets = 0;     // the clock went back: history cleared
  std::size_t dropped_reset = 0;   // queued scans of the old clock, dropped by a reset
  std::size_t odometry_out_of_order = 0, imu_out_of_order = 0;
  std::size_t odometry_stale = 0, imu_stale = 0;
};

class LivePairing {
 public:
  // `odometry`: scans need an odometry pose (false: registration alone);
  // `imu`: and an IMU heading.
  LivePairing(std::size_t queue_size, double max_wait_s, bool odometry, bool imu);

  // False (and counted) when the stamp does not increase.
  bool add_scan(PendingScan scan);
  bool add_odometry(double stamp, const Pose3& base);
  bool add_imu(double stamp, const Pose3& orientation);

  // The oldest scan that can be mapped now, with its pose; skips (and
  // counts) those that never can. `now` is the receiver's clock.
  std::optional<PendingScan> next(double now);

  std::size_t queued() const { return queue_.size(); }
  // Scans stamped far back, held until the next messages tell a stale one
  // from a clock gone back.
  std::size_t held() const { return held_scans_.size(); }
  const PairingCounts& counts() const { return counts_; }

 private:
  // Kept behind the newest message: a scan older than this is stale anyway.
  static constexpr double kHistoryS = 10.0;
  static constexpr double kTimeResetS = 1.0;
  // Messages far back in a row that make a clock gone back: at 10 Hz
  // scans and 50 Hz odometry, 60 ms of a replayed bag.
  static constexpr std::size_t kResetAfter = 3;

  enum class Stream { Scans, Odometry, Imu };
  struct HeldPose {
    Stream stream;
    double stamp;
    Pose3 pose;
  };

  // A message of `stream` on the clock that was: what is held is stale.
  void on_time();
  // One more held message: true when it makes a clock gone back, which
  // then is reset and the held messages taken on the new clock.
  bool held_one_more();
  void reset();
  bool add_to(PoseTrack& track, Stream stream, std::size_t& refused, double stamp, const Pose3& pose);
  bool queue_scan(PendingScan scan);

  std::size_t queue_size_;
  double max_wait_s_;
  bool need_odometry_, need_imu_;
  std::deque<PendingScan> queue_;
  PoseTrack odometry_, imu_;
  std::optional<double> last_stamp_;
  std::vector<PendingScan> held_scans_;
  std::vector<HeldPose> held_poses_;
  PairingCounts counts_;
};

}  // namespace esoc
