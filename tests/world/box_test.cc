#include "world/box.h"

#include <gtest/gtest.h>

#include <numbers>

namespace els {
namespace {

TEST(BoxTest, CornersOfAnAxisAlignedBox) {
  const Box b{{1, 2, 3}, {0.5, 1, 2}, 0};
  const auto c = b.Corners();
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3d(0.5, 1, 1)));
  EXPECT_TRUE(c[7].isApprox(Eigen::Vector3d(1.5, 3, 5)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3d(1.5, 1, 1)));
  EXPECT_DOUBLE_EQ(b.Volume(), 8.0);
}

TEST(BoxTest, YawTurnsTheAxesCounterClockwise) {
  const Box b{{0, 0, 0}, {2, 1, 1}, std::numbers::pi / 2};
  EXPECT_TRUE(b.AxisX().isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(b.AxisY().isApprox(Eigen::Vector3d(-1, 0, 0)));
  // The +x corner of the box frame now lies along +y in the world.
  EXPECT_NEAR(b.Corners()[7].y(), 2, 1e-12);
  EXPECT_NEAR(b.Corners()[7].x(), -1, 1e-12);
}

}  // namespace
}  // namespace els
