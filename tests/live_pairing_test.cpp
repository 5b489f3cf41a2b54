// Live scans and odometry paired with made-up clocks: a scan waits for the
// odometry after its stamp, up to a limit; the queue is bounded and drops
// the oldest; every scan lost is counted by why.
#include "core/live_pairing.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

Pose3 at_x(double x) {
  Pose3 p = Pose3::Identity();
  p.translation().x() = x;
  return p;
}

PendingScan scan(double stamp, double arrived) {
  PendingScan s;
  s.stamp = stamp;
  s.arrived = arrived;
  s.name = "scan at " + std::to_string(stamp);
  return s;
}

TEST(LivePairing, AScanWaitsForTheOdometryAfterItsStamp) {
  LivePairing p(4, 0.5, true, false);
  p.add_odometry(0.0, at_x(0));
  p.add_scan(scan(0.05, 10.0));
  EXPECT_FALSE(p.next(10.1));  // no odometry after 0.05 yet
  p.add_odometry(0.1, at_x(1));
  const auto s = p.next(10.12);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->pose->translation().x(), 0.5, 1e-12);
  EXPECT_EQ(p.counts().unbracketed, 0u);
}

TEST(LivePairing, AScanThatWaitedTooLongIsSkippedAndCounted) {
  LivePairing p(4, 0.5, true, false);
  p.add_odometry(0.0, at_x(0));
  p.add_scan(scan(0.05, 10.0));
  EXPECT_FALSE(p.next(10.4));
  EXPECT_FALSE(p.next(10.6));
  EXPECT_EQ(p.counts().unbracketed, 1u);
  EXPECT_EQ(p.queued(), 0u);
}

TEST(LivePairing, AScanOlderThanTheOdometryKeptIsSkippedAtOnce) {
  LivePairing p(4, 5, true, false);
  p.add_odometry(1.0, at_x(0));
  p.add_odometry(2.0, at_x(1));
  p.add_scan(scan(0.5, 10.0));
  p.add_scan(scan(1.5, 10.0));
  const auto s = p.next(10.0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->stamp, 1.5);
  EXPECT_EQ(p.counts().unbracketed, 1u);
}

TEST(LivePairing, AFullQueueDropsTheOldestAndCountsIt) {
  LivePairing p(2, 5, true, false);
  for (int i = 0; i < 5; ++i) p.add_scan(scan(1 + 0.1 * i, 10));
  EXPECT_EQ(p.queued(), 2u);
  EXPECT_EQ(p.counts().dropped_queue, 3u);
  EXPECT_EQ(p.counts().received, 5u);
  p.add_odometry(1.0, at_x(0));
  p.add_odometry(2.0, at_x(1));
  EXPECT_NEAR(p.next(10)->stamp, 1.3, 1e-12);  // the two newest remain
  EXPECT_NEAR(p.next(10)->stamp, 1.4, 1e-12);
}

TEST(LivePairing, StampsThatDoNotIncreaseAreCountedAndRefused) {
  LivePairing p(4, 5, true, false);
  EXPECT_TRUE(p.add_scan(scan(1.0, 0)));
  EXPECT_FALSE(p.add_scan(scan(1.0, 0)));
  EXPECT_FALSE(p.add_scan(scan(0.5, 0)));
  EXPECT_TRUE(p.add_odometry(1.0, at_x(0)));
  EXPECT_FALSE(p.add_odometry(0.9, at_x(0)));
  EXPECT_EQ(p.counts().out_of_order, 2u);
  EXPECT_EQ(p.counts().odometry_out_of_order, 1u);
  EXPECT_EQ(p.queued(), 1u);
}

TEST(LivePairing, AClockThatGoesBackStartsPairingAgainAndIsCounted) {
  // A clock set back 10 s (a simulation restarted): without the reset every
  // later scan would be refused as out of order.
  LivePairing p(4, 5, true, false);
  for (int pass = 0; pass < 2; ++pass) {
    const double t0 = 100 - 10 * pass;
    for (int i = 0; i < 10; ++i) p.add_odometry(t0 + 0.1 * i, at_x(i));
    for (int i = 1; i < 9; ++i) EXPECT_TRUE(p.add_scan(scan(t0 + 0.05 + 0.1 * i, 20 * pass + i))) << pass << " " << i;
    if (pass == 0) {
      EXPECT_NE(p.next(20), std::nullopt);  // one paired, the rest still queued at the reset
    }
  }
  EXPECT_EQ(p.counts().time_resets, 1u);
  EXPECT_EQ(p.counts().dropped_reset, 3u);  // of the 4 the queue holds, one was taken
  EXPECT_EQ(p.counts().out_of_order, 0u);
  std::size_t paired = 0;
  while (const auto s = p.next(40)) {
    ASSERT_TRUE(s->pose);
    EXPECT_NEAR(s->pose->translation().x(), (s->stamp - 90) * 10, 1e-9);  // the new clock's odometry
    ++paired;
  }
  EXPECT_EQ(paired, 4u);
  // A step back under a second is a message out of order, not a new clock.
  EXPECT_FALSE(p.add_scan(scan(90.5, 41)));
  EXPECT_EQ(p.counts().out_of_order, 1u);
  EXPECT_EQ(p.counts().time_resets, 1u);
}

// One message stamped 5 s back among messages on time (a driver's stale
// buffer, a clock glitch) is not a clock gone back: it is skipped and
// counted, and the queue and the histories stay.
TEST(LivePairing, AMessageStampedFarBackAloneIsCountedStaleAndClearsNothing) {
  LivePairing p(4, 5, true, false);
  for (int i = 0; i < 20; ++i) p.add_odometry(10 + 0.1 * i, at_x(i));
  EXPECT_TRUE(p.add_scan(scan(10.55, 20)));
  EXPECT_TRUE(p.add_scan(scan(10.65, 20)));
  EXPECT_TRUE(p.add_scan(scan(5.65, 20)));  // held
  EXPECT_EQ(p.held(), 1u);
  p.add_odometry(12.0, at_x(20));  // on the clock that was: the held scan was stale
  EXPECT_TRUE(p.add_odometry(6.0, at_x(0)));  // held, then stale
  EXPECT_TRUE(p.add_scan(scan(10.75, 20)));
  EXPECT_EQ(p.counts().stale, 1u);
  EXPECT_EQ(p.counts().odometry_stale, 1u);
  EXPECT_EQ(p.counts().time_resets, 0u);
  EXPECT_EQ(p.held(), 0u);
  std::vector<double> paired;
  while (const auto s = p.next(21)) paired.push_back(s->stamp);
  EXPECT_EQ(paired, (std::vector<double>{10.55, 10.65, 10.75}));
}

// Every scan added ends in one count, or is still queued or held, over
// seeded streams of scans, odometry and takes with stamps on time, repeated,
// a little back, far back alone and far back for good (clock resets).
TEST(LivePairing, EveryScanEndsInExactlyOneCountOrIsStillQueued) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    LivePairing p(4, 0.3, true, false);
    double clock = 100, now = 0, odometry = 100;
    std::size_t delivered = 0;
    for (int event = 0; event < 3000; ++event) {
      now += 0.01;
      const double r = u(rng);
      if (r < 0.005) clock -= 20;  // the clock goes back for good
      if (r < 0.4) {
        odometry = (odometry > clock + 10 ? clock : std::max(odometry, clock)) + 0.02;  // its clock goes back too
        p.add_odometry(u(rng) < 0.01 ? odometry - 5 : odometry, at_x(odometry));
      } else if (r < 0.7) {
        clock += 0.1;
        const double pick = u(rng);
        const double stamp = pick < 0.02 ? clock - 5 : pick < 0.05 ? clock - 0.3 : pick < 0.07 ? clock - 0.1 : clock;
        p.add_scan(scan(stamp, now));
      } else if (const auto s = p.next(now)) {
        ++delivered;
      }
    }
    const PairingCounts& c = p.counts();
    EXPECT_EQ(c.received, delivered + c.dropped_queue + c.unbracketed + c.out_of_order + c.stale + c.dropped_reset +
                              p.queued() + p.held())
        << "seed " << seed;
    EXPECT_GT(c.time_resets, 0u) << "seed " << seed;
    EXPECT_GT(c.stale, 0u) << "seed " << seed;
  }
}

TEST(LivePairing, WithoutOdometryScansAreReadyAtOnce) {
  LivePairing p(4, 0.5, false, false);
  p.add_scan(scan(1.0, 0));
  const auto s = p.next(0);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->pose);
}

TEST(LivePairing, TheImuHeadingReplacesTheOdometrysYaw) {
  LivePairing p(4, 0.5, true, true);
  p.add_odometry(0.0, at_x(0));
  p.add_odometry(1.0, at_x(1));
  p.add_scan(scan(0.5, 0));
  EXPECT_FALSE(p.next(0.1));  // waits for the IMU too
  Pose3 turned = Pose3::Identity();
  turned.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.add_imu(0.0, turned);
  p.add_imu(1.0, turned);
  const auto s = p.next(0.1);
  ASSERT_TRUE(s);
  EXPECT_NEAR(planar(*s->pose).yaw, 0.4, 1e-12);
  EXPECT_NEAR(s->pose->translation().x(), 0.5, 1e-12);
}

TEST(LivePairing, TheOdometryHistoryStaysBounded) {
  LivePairing p(4, 0.5, true, false);
  for (int i = 0; i < 100000; ++i) p.add_odometry(i * 0.01, at_x(i));
  p.add_scan(scan(500, 0));  // 10 s of history kept: 500 is older than it
  EXPECT_FALSE(p.next(0));
  EXPECT_EQ(p.counts().unbracketed, 1u);
  p.add_scan(scan(995, 0));
  EXPECT_TRUE(p.next(0));
}

}  // namespace
}  // namespace esoc::test
