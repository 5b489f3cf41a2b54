// Stamped poses: a scan between two odometry messages gets the pose of a
// uniform motion between them; outside the track, nothing. And the frame
// tree that finds the LiDAR's mount.
#include <cmath>

#include "core/frame_tree.hpp"
#include "core/pose_track.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

Pose3 pose(double x, double y, double z, double yaw, double pitch = 0) {
  return pose_xyz_rpy(x, y, z, 0, pitch, yaw);
}

double distance(const Pose3& a, const Pose3& b) {
  return (a.translation() - b.translation()).norm() + Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(PoseTrack, UniformMotionIsRecoveredBetweenMessages) {
  // 0.3 m/s along a heading with a 0.5 rad/s turn, sampled at 27 Hz.
  auto truth = [](double t) { return pose(0.3 * t, -0.1 * t, 0.02 * t, 0.5 * t, 0.01); };
  PoseTrack track;
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(track.add(i / 27.0, truth(i / 27.0)));
  for (double t = 0; t <= 59 / 27.0; t += 0.1) {
    const auto p = track.at(t);
    ASSERT_TRUE(p) << t;
    // Translation is linear; the rotation is one slerp of a constant rate.
    EXPECT_LT(distance(*p, truth(t)), 1e-12) << t;
  }
}

TEST(PoseTrack, AMessagesOwnStampGivesItsPoseExactly) {
  PoseTrack track;
  track.add(1.0, pose(1, 2, 3, 0.3));
  track.add(2.0, pose(4, 5, 6, 0.9, 0.2));
  EXPECT_TRUE(track.at(2.0)->isApprox(pose(4, 5, 6, 0.9, 0.2), 0));
  EXPECT_TRUE(track.at(1.0)->isApprox(pose(1, 2, 3, 0.3), 0));
}

TEST(PoseTrack, OutsideTheTrackThereIsNoPose) {
  PoseTrack track;
  EXPECT_FALSE(track.at(0));
  track.add(1.0, pose(0, 0, 0, 0));
  EXPECT_FALSE(track.at(1.5));
  track.add(2.0, pose(1, 0, 0, 0));
  EXPECT_FALSE(track.at(0.999));
  EXPECT_FALSE(track.at(2.001));
  EXPECT_NEAR(track.at(1.25)->translation().x(), 0.25, 1e-15);
}

TEST(PoseTrack, StampsThatDoNotIncreaseAreRefused) {
  PoseTrack track;
  EXPECT_TRUE(track.add(1.0, pose(0, 0, 0, 0)));
  EXPECT_FALSE(track.add(1.0, pose(1, 0, 0, 0)));
  EXPECT_FALSE(track.add(0.5, pose(1, 0, 0, 0)));
  EXPECT_EQ(track.size(), 1u);
}

TEST(PoseTrack, ForgettingKeepsThePoseBracketingFromBelow) {
  PoseTrack track;
  for (int i = 0; i < 10; ++i) track.add(i, pose(i, 0, 0, 0));
  track.forget_before(4.5);
  EXPECT_EQ(track.first_time(), 4);
  EXPECT_NEAR(track.at(4.5)->translation().x(), 4.5, 1e-15);
  track.forget_before(100);
  EXPECT_EQ(track.size(), 1u);
}

TEST(PoseTrack, TurnsTakeTheShortWayRound) {
  PoseTrack track;
  track.add(0, pose(0, 0, 0, M_PI - 0.1));
  track.add(1, pose(0, 0, 0, -M_PI + 0.1));
  EXPECT_NEAR(std::fabs(planar(*track.at(0.5)).yaw), M_PI, 1e-12);
}

TEST(WithYaw, SetsTheHeadingAndKeepsTiltAndPosition) {
  const Pose3 p = with_yaw(pose(1, 2, 3, 0.4, 0.1), -2.0);
  EXPECT_NEAR(planar(p).yaw, -2.0, 1e-12);
  EXPECT_LT(distance(p, pose(1, 2, 3, -2.0, 0.1)), 1e-12);
}

TEST(FrameTree, ComposesTheChainFromAnAncestor) {
  FrameTree tree;
  tree.add("base_link", "mast", pose(0.1, 0, 0.3, 0));
  tree.add("mast", "rslidar", pose(0, 0, 0.1, M_PI / 2));
  const auto m = tree.find("base_link", "rslidar");
  ASSERT_TRUE(m);
  EXPECT_LT(distance(*m, pose(0.1, 0, 0.3, 0) * pose(0, 0, 0.1, M_PI / 2)), 1e-15);
  EXPECT_TRUE(tree.find("rslidar", "rslidar")->isApprox(Pose3::Identity()));
  EXPECT_FALSE(tree.find("rslidar", "base_link"));  // only downwards
  EXPECT_FALSE(tree.find("odom", "rslidar"));
}

TEST(FrameTree, ACycleEndsTheWalk) {
  FrameTree tree;
  tree.add("a", "b", pose(1, 0, 0, 0));
  tree.add("b", "a", pose(1, 0, 0, 0));
  EXPECT_FALSE(tree.find("c", "a"));
}

}  // namespace
}  // namespace esoc::test
