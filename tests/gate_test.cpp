// The odometry gate and the revisit rule (paper 4.2.2, semantics step 1).
#include <cmath>

#include <gtest/gtest.h>

#include "support/support.hpp"

namespace esoc {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Gate, FirstScanInitialisesTheMap) {
  Gate g{GateParams{}};
  EXPECT_EQ(g.decide({3.0, -2.0, 1.0}), Outcome::Init);
}

TEST(Gate, SmallMotionIsSkipped) {
  Gate g{GateParams{}};
  g.decide({0, 0, 0});
  EXPECT_EQ(g.decide({0.099, 0.0, 0}), Outcome::Skipped);
  EXPECT_EQ(g.decide({0.0, -0.099, 0.99 * kDeg}), Outcome::Skipped);
}

TEST(Gate, TenCentimetresOnEitherAxisTrigger) {
  Gate g{GateParams{}};
  g.decide({0, 0, 0});
  EXPECT_EQ(g.decide({0.1001, 0, 0}), Outcome::Integrated);
  EXPECT_EQ(g.decide({0.1001, -0.1001, 0}), Outcome::Integrated);  // measured from the last triggered pose
}

TEST(Gate, SkippedScansDoNotMoveTheReference) {
  Gate g{GateParams{}};
  g.decide({0, 0, 0});
  EXPECT_EQ(g.decide({0.06, 0, 0}), Outcome::Skipped);
  EXPECT_EQ(g.decide({0.12, 0, 0}), Outcome::Integrated);  // 0.12 from the reference, not 0.06
}

TEST(Gate, OneDegreeTriggersAndATurnInPlaceIsARevisit) {
  Gate g{GateParams{}};
  g.decide({1, 1, 0});
  EXPECT_EQ(g.decide({1, 1, 0.5 * kDeg}), Outcome::Skipped);
  EXPECT_EQ(g.decide({1, 1, 1.0 * kDeg}), Outcome::Revisit);
  EXPECT_EQ(g.map_frame().yaw, 1.0 * kDeg);  // the map follows the turn
  for (int i = 2; i <= 90; ++i) EXPECT_EQ(g.decide({1.0, 1.0, i * 1.01 * kDeg}), Outcome::Revisit);
}

TEST(Gate, YawDifferenceWrapsAroundPi) {
  Gate g{GateParams{}};
  g.decide({0, 0, 179.7 * kDeg});
  EXPECT_EQ(g.decide({0, 0, -179.8 * kDeg}), Outcome::Skipped);  // 0.5 degrees
  EXPECT_EQ(g.decide({0, 0, -179.0 * kDeg}), Outcome::Revisit);  // 1.3 degrees
}

TEST(Gate, ReturningToAnIntegratedPositionIsARevisit) {
  Gate g{GateParams{}};
  g.decide({0, 0, 0});
  EXPECT_EQ(g.decide({0.5, 0, 0}), Outcome::Integrated);
  EXPECT_EQ(g.decide({1.0, 0, 0}), Outcome::Integrated);
  EXPECT_EQ(g.decide({0.55, 0.05, 0}), Outcome::Revisit);  // within 0.10 of (0.5, 0) on both axes
  EXPECT_EQ(g.decide({0.55, 0.2, 0}), Outcome::Integrated);  // 0.2 off on y
}

TEST(Gate, RevisitsAreNotRememberedAsIntegrated) {
  Params p;
  Gate g{p.gate};
  g.decide({0, 0, 0});
  EXPECT_EQ(g.decide({0.05, 0.05, 2 * kDeg}), Outcome::Revisit);
  // (0.16, 0.05) is 0.11 from (0.05, 0.05), which was only a revisit: it is
  // new, and 0.16 from the integrated origin.
  EXPECT_EQ(g.decide({0.16, 0.05, 2 * kDeg}), Outcome::Integrated);
}

}  // namespace
}  // namespace esoc
