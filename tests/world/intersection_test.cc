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

TEST(IntersectionTest, TwoCubesOnTheGroundShareTheirBottomFace) {
  // Proposals from a lifted colour image: both rest on z = 0, so the hull of
  // the twelve half-spaces has two identical bottom planes (this pair once
  // crashed CGAL's face triangulation).
  const Box a{{-3.571410161513775, -1.2214101615137751, 0.4}, {0.4, 0.4, 0.4}, 1.0471975511965976};
  const Box b{{-3.974177275328481, -1.6230077554195743, 0.775}, {0.775, 0.775, 0.775}, 1.3089969389957472};
  // The footprints' overlap, counted on a fine grid, times the lower height.
  constexpr int kSteps = 400;
  int inside = 0;
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j) {
      const Eigen::Vector3d p(a.center.x() + 1.2 * ((i + 0.5) / kSteps - 0.5),
                              a.center.y() + 1.2 * ((j + 0.5) / kSteps - 0.5), 0.1);
      auto within = [&p](const Box& box) {
        const Eigen::Vector3d d = p - box.center;
        return std::abs(d.dot(box.AxisX())) <= box.half_extents.x() && std::abs(d.dot(box.AxisY())) <= box.half_extents.y();
      };
      inside += within(a) && within(b);
    }
  const double cell = std::pow(1.2 / kSteps, 2);  // the square of side 1.2 holds a's footprint
  EXPECT_NEAR(IntersectionVolume(a, b), inside * cell * 0.8, 0.01);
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
