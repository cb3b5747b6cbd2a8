#include "world/intersection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace els {
namespace {

Box Unit(double x, double y, double z, double yaw = 0) { return Box{{x, y, z}, {0.5, 0.5, 0.5}, yaw}; }

TEST(IntersectionTest, OverlapAlongOneAxis) {
  EXPECT_NEAR(IntersectionVolume(Unit(0, 0, 0), Unit(0.5, 0, 0)), 0.5, 1e-9);
  EXPECT_NEAR(Iou3d(Unit(0, 0, 0), Unit(0.5, 0, 0)), 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(PenetrationDepth(Unit(0, 0, 0), Unit(0.5, 0, 0)), 0.25, 1e-9);
  EXPECT_TRUE(Interpenetrate(Unit(0, 0, 0), Unit(0.5, 0, 0)));
}

TEST(IntersectionTest, TouchingAndDisjointBoxesDoNotInterpenetrate) {
  EXPECT_FALSE(Interpenetrate(Unit(0, 0, 0), Unit(1, 0, 0)));    // faces touch
  EXPECT_FALSE(Interpenetrate(Unit(0, 0, 0), Unit(1, 1, 0)));    // edges touch
  EXPECT_FALSE(Interpenetrate(Unit(0, 0, 0), Unit(0.9, 0.9, 0, std::numbers::pi / 4)));
  EXPECT_FALSE(Interpenetrate(Unit(0, 0, 0), Unit(5, 0, 0)));
  EXPECT_EQ(IntersectionVolume(Unit(0, 0, 0), Unit(1, 0, 0)), 0.0);
  EXPECT_EQ(Iou3d(Unit(0, 0, 0), Unit(3, 0, 0)), 0.0);
}

TEST(IntersectionTest, ATurnedCubeMeetsItselfInAnOctagonalPrism) {
  // A unit square and the same square turned 45 degrees share a regular
  // octagon of area 2 (sqrt(2) - 1).
  const double octagon = 2 * (std::sqrt(2.0) - 1);
  EXPECT_NEAR(IntersectionVolume(Unit(0, 0, 0), Unit(0, 0, 0, std::numbers::pi / 4)), octagon, 1e-9);
}

TEST(IntersectionTest, ContainedBoxSharesItsWholeVolume) {
  const Box big{{0, 0, 0}, {2, 2, 2}, 0.3};
  const Box small{{0.2, -0.1, 0.4}, {0.3, 0.2, 0.1}, 1.1};
  EXPECT_NEAR(IntersectionVolume(big, small), small.Volume(), 1e-9);
  EXPECT_NEAR(Iou3d(big, small), small.Volume() / big.Volume(), 1e-9);
}

TEST(IntersectionTest, IdenticalBoxesHaveIouOne) {
  const Box b{{1, -2, 0.3}, {0.4, 0.7, 0.3}, 0.8};
  EXPECT_NEAR(Iou3d(b, b), 1.0, 1e-9);
}

}  // namespace
}  // namespace els
