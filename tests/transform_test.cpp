// The transform property (semantics step 5): a static world scanned from two
// poses lands on the same map points after the map transform.
#include <cmath>

#include "core/pose.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// The LiDAR 0.4 m above the floor.
Pose3 lidar_at(double x, double y, double yaw) { return planar_pose(x, y, yaw, 0.4); }

std::vector<float> in_frame(const std::vector<Eigen::Vector3d>& world, const Pose3& pose) {
  std::vector<float> xyz;
  for (const auto& w : world) {
    const Eigen::Vector3d p = pose.inverse() * w;
    xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
  }
  return xyz;
}

class TransformProperty : public ::testing::TestWithParam<std::string> {};

TEST_P(TransformProperty, StaticWorldSeenFromTwoPosesLandsOnTheSamePoints) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0), z(0.0, 2.0);
  std::vector<Eigen::Vector3d> world(3000);
  for (auto& w : world) w = Eigen::Vector3d(u(rng), u(rng), z(rng));
  const Pose3 poses[][2] = {{lidar_at(0, 0, 0), lidar_at(0.3, 0, 0)},
                            {lidar_at(1.0, -2.0, 0.3), lidar_at(1.2, -1.9, 0.5)},
                            {lidar_at(-3.0, 2.0, 3.1), lidar_at(-3.1, 2.2, -3.0)},  // across +-pi
                            {lidar_at(2.0, 2.0, -1.5), lidar_at(2.0, 2.0, 0.2)}};   // turn in place
  for (const auto& pair : poses) {
    auto backend = make_backend(GetParam(), Params{});
    backend->load_map(in_frame(world, pair[0]));
    backend->map_transform(relative_motion(planar(pair[0]), planar(pair[1])));
    const std::vector<float> moved = backend->read_map();
    const std::vector<float> expected = in_frame(world, pair[1]);
    ASSERT_EQ(moved.size(), expected.size());
    double worst = 0;
    for (std::size_t i = 0; i < moved.size(); ++i) worst = std::max(worst, double(std::fabs(moved[i] - expected[i])));
    EXPECT_LT(worst, 1e-3) << "worst axis error " << worst << " m";
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, TransformProperty, ::testing::Values("reference", "opencl"));

TEST(RelativeMotion, IsTheInverseOfThePoseChangeInFrameJ) {
  const PlanarPose j{1.0, 2.0, M_PI / 2}, k{1.0, 3.0, M_PI};
  const esoc_motion m = relative_motion(j, k);
  EXPECT_NEAR(m.diff_x, 1.0, 1e-7);  // one metre ahead of j
  EXPECT_NEAR(m.diff_y, 0.0, 1e-7);
  EXPECT_NEAR(m.sin_theta, 1.0, 1e-7);
  EXPECT_NEAR(m.cos_theta, 0.0, 1e-7);
}

TEST(Planar, YawIsTheHeadingOfTheLidarXAxis) {
  const Pose3 p = pose_xyz_rpy(4, 5, 6, 0, 0.1, 0.7);
  const PlanarPose q = planar(p);
  EXPECT_DOUBLE_EQ(q.x, 4);
  EXPECT_DOUBLE_EQ(q.y, 5);
  EXPECT_NEAR(q.yaw, 0.7, 1e-12);
}

}  // namespace
}  // namespace esoc::test
