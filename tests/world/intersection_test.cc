#include "world/intersection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "world/random.h"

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

TEST(IntersectionTest, AThinSliverStillHasItsVolume) {
  EXPECT_NEAR(IntersectionVolume(Unit(0, 0, 0), Unit(1 - 1e-7, 0, 0)), 1e-7, 1e-12);
  // Stacked 1e-7 deep: the footprint overlap (a unit-tall prism) times 1e-7.
  const double prism = IntersectionVolume(Unit(0, 0, 0), Unit(0, 0, 0, 0.4));
  EXPECT_NEAR(IntersectionVolume(Unit(0, 0, 0), Unit(0, 0, 1 - 1e-7, 0.4)), prism * 1e-7, 1e-12);
}

TEST(IntersectionTest, IouAboveAgreesWithTheExactIou) {
  Rng rng(7);
  int exact_above = 0;
  for (int i = 0; i < 2000; ++i) {
    auto random_box = [&rng] {
      return Box{{rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0.1, 0.8)},
                 {rng.Uniform(0.1, 0.8), rng.Uniform(0.1, 0.8), rng.Uniform(0.1, 0.8)}, rng.Uniform(-3.2, 3.2)};
    };
    const Box a = random_box(), b = random_box();
    for (double threshold : {0.0, 0.1, 0.3}) {
      const bool above = Iou3d(a, b) > threshold;
      exact_above += above;
      ASSERT_EQ(IouAbove(a, b, threshold), above) << i << " at " << threshold;
    }
  }
  EXPECT_GT(exact_above, 500);  // the pairs do overlap often
}

}  // namespace
}  // namespace els
