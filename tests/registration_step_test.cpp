// Registration's maths without a map (docs/registration.md, steps 5-7): the
// Gauss-Newton step, the pose maths, the planes, the parameter checks.
#include <cmath>
#include <string>

#include "common/esoc_hash.h"
#include "core/registration/gauss_newton.hpp"
#include "support/registration.hpp"
#include "support/support.hpp"

namespace esoc::test {
namespace {

// A wall at x = 3, on a voxel face, seen with noise: the voxels on either
// side hold points 1 cm off it, each on its own side. A point on the
// wall is on the plane of either voxel (through the mean of its point and
// its neighbours' along the normal), not 1 cm off the voxel's point.
TEST(Registration, APlaneIsThroughItsNeighbourhoodNotThroughTheVoxelsPoint) {
  const float leaf = 0.05f, inv_leaf = 1 / leaf, spread = 0.01f;
  std::vector<esoc_map_slot> map(64);
  const std::uint32_t mask = static_cast<std::uint32_t>(map.size() - 1);
  for (esoc_map_slot& s : map) s.key = ESOC_EMPTY_KEY;
  std::uint32_t inside = 0, outside = 0;
  for (int side = -1; side <= 1; side += 2)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        const esoc_p3f at{3.0f + side * spread, 1.025f + y * leaf, 0.525f + z * leaf};
        const esoc_u64 key = esoc_voxel_key(at, inv_leaf);
        const std::uint32_t slot = esoc_map_find(map.data(), key, mask);
        map[slot] = esoc_map_slot{key, at.x, at.y, at.z, 0, 0, 0, 0, 0.0f};
        if (y == 0 && z == 0) (side < 0 ? inside : outside) = slot;
      }
  for (const std::uint32_t slot : {inside, outside}) {
    esoc_fit_plane(map.data(), mask, slot);
    ASSERT_TRUE(esoc_has_plane(&map[slot]));
    const esoc_p3f n{map[slot].nx / ESOC_NORMAL_ONE, map[slot].ny / ESOC_NORMAL_ONE, map[slot].nz / ESOC_NORMAL_ONE};
    const esoc_p3f on_wall{3.0f, 1.03f, 0.52f};
    EXPECT_NEAR(std::abs(n.x), 1.0f, 1e-4f);
    EXPECT_NEAR(esoc_plane_residual(&map[slot], n, on_wall), 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(esoc_dot(n, esoc_sub(on_wall, esoc_slot_point(&map[slot])))), spread, 1e-6f);
  }
}

TEST(Registration, ADegeneracyBoundOutsideZeroToOneIsRefusedNamingIt) {
  for (const bool planar : {false, true}) {
    Params p = reg_params();
    double& bound = planar ? p.registration.degeneracy_no_odometry : p.registration.degeneracy;
    const std::string name = planar ? "registration-degeneracy-no-odometry" : "registration-degeneracy:";
    for (const double bad : {0.0, -0.01, 1.0, std::nan("")}) {
      bound = bad;
      try {
        p.validate();
        ADD_FAILURE() << name << " " << bad << " accepted";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
    }
    bound = 0.005;
    EXPECT_NO_THROW(p.validate());
  }
}

TEST(Registration, TheStepBetweenTwoPosesMovesTheFirstOntoTheSecond) {
  const Pose3 from = moved(start(), 0.3, -0.2, 0.1, 20, 5, -3), to = moved(from, -0.05, 0.02, 0.01, -7, 2, 1);
  const Pose3 back = apply_step(from, step_between(from, to));
  EXPECT_LT((back.translation() - to.translation()).norm(), 1e-12);
  EXPECT_LT(angle_deg(back, to), 1e-9);
  EXPECT_LT(step_between(to, to).norm(), 1e-15);
}

TEST(Registration, ANegativeOrNonFiniteTiltErrorIsRefusedNamingIt) {
  Params p = reg_params();
  for (const double bad : {-0.001, std::nan(""), HUGE_VAL}) {
    p.registration.odometry_tilt_error_deg = bad;
    try {
      p.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("odometry-tilt-error"), std::string::npos) << e.what();
    }
  }
  p.registration.odometry_tilt_error_deg = 0;
  EXPECT_NO_THROW(p.validate());
}

// The system's term (a, b), a <= b, set to v.
void set_term(RegistrationSystem& s, int a, int b, double v) {
  s[esoc_reg_h_index(a, b)] = static_cast<std::int64_t>(v * ESOC_REG_ONE);
}

// The step with the default bounds, from an odometry prior or without one.
RegistrationStep default_step(const RegistrationSystem& s, Registration mode, bool odometry) {
  const Params p;
  return solve_step(s, mode, 1.0, odometry ? p.registration.degeneracy : p.registration.degeneracy_no_odometry,
                    p.registration.degeneracy);
}

TEST(Registration, TheStepSolvesWhatTheGeometryFixesAndHoldsTheRest) {
  // One term per direction: translation x and y seen, z not; rotations seen.
  RegistrationSystem s{};
  for (const int a : {0, 1, 3, 4, 5}) set_term(s, a, a, 100);
  s[ESOC_REG_G + 0] = static_cast<std::int64_t>(-1.0 * ESOC_REG_ONE);  // asks for +0.01 m on x
  s[ESOC_REG_G + 2] = static_cast<std::int64_t>(-5.0 * ESOC_REG_ONE);  // z: no curvature, must stay
  const RegistrationStep step = default_step(s, Registration::SixDof, true);
  EXPECT_FALSE(step.degenerate);
  EXPECT_EQ(step.held, 1u);
  EXPECT_NEAR(step.delta(0), 0.01, 1e-9);
  EXPECT_NEAR(step.delta(2), 0.0, 1e-12);
  EXPECT_TRUE(default_step(RegistrationSystem{}, Registration::Planar, true).degenerate);
}

TEST(Registration, WithoutOdometryAWeaklySeenYawIsSolvedAndAsWeakARollHeld) {
  // Translations seen (weight 300); pitch seen; roll and yaw each seen at
  // an eigenvalue of 0.02 per unit weight, between the two bounds.
  RegistrationSystem s{};
  for (const int a : {0, 1, 2, 4}) set_term(s, a, a, 100);
  set_term(s, 3, 3, 0.02 * 300);
  set_term(s, 5, 5, 0.02 * 300);
  s[ESOC_REG_G + 3] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // would be 0.01 rad of roll
  s[ESOC_REG_G + 5] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // asks for 0.01 rad of yaw
  EXPECT_EQ(default_step(s, Registration::SixDof, true).held, 2u);  // odometry: both held
  const RegistrationStep step = default_step(s, Registration::SixDof, false);
  EXPECT_EQ(step.held, 1u);
  EXPECT_NEAR(step.delta(3), 0.0, 1e-12);
  EXPECT_NEAR(step.delta(5), 0.01, 1e-7);  // 0.06 in units of 2^-24
}

TEST(Registration, AWeaklySeenRollIsWeighedAsTheScansInformationAgainstThePriors) {
  // Translations and pitch seen (weight 300); roll and yaw each at an
  // eigenvalue of 0.02 per unit weight, below the bound; residuals of 1 cm.
  RegistrationSystem s{};
  for (const int a : {0, 1, 2, 4}) set_term(s, a, a, 100);
  set_term(s, 3, 3, 0.02 * 300);
  set_term(s, 5, 5, 0.02 * 300);
  s[ESOC_REG_E] = static_cast<std::int64_t>(1e-4 * 300 * ESOC_REG_ONE);
  s[ESOC_REG_G + 3] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);  // solved alone: 0.01 rad of roll
  s[ESOC_REG_G + 5] = static_cast<std::int64_t>(-0.06 * ESOC_REG_ONE);
  const Params p;
  OutOfPlanePrior prior;
  prior.error_m = 0.005;
  // The scan's information 300 * 0.02 / 1e-4 = 60000, the prior's 1 / 0.005^2 = 40000.
  RegistrationStep step = solve_step(s, Registration::SixDof, 1.0, p.registration.degeneracy,
                                     p.registration.degeneracy, &prior);
  EXPECT_EQ(step.weighed, 1u);
  EXPECT_EQ(step.held, 1u);  // the yaw: x, y and yaw are the odometry's to drift in
  EXPECT_NEAR(step.delta(3), 0.01 * 0.6, 1e-6);
  EXPECT_NEAR(step.delta(5), 0.0, 1e-12);
  // Already 0.01 rad off the prior, where the scan wants 0.01 more: the
  // prior pulls back by its share, 0.4 of the offset.
  prior.offset(3) = 0.01;
  step = solve_step(s, Registration::SixDof, 1.0, p.registration.degeneracy, p.registration.degeneracy, &prior);
  EXPECT_NEAR(step.delta(3), 0.01 * 0.6 - 0.01 * 0.4, 1e-6);
  EXPECT_EQ(solve_step(s, Registration::SixDof, 1.0, p.registration.degeneracy, p.registration.degeneracy).weighed,
            0u);  // no prior given: held
}

}  // namespace
}  // namespace esoc::test
