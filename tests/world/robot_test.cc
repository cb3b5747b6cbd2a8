#include "world/robot.h"

#include <gtest/gtest.h>

#include <numbers>

#include "lang/base/file.h"

namespace els {
namespace {

std::string Iiwa() { return std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf"; }

TEST(RobotTest, ReadsTheIiwaChain) {
  const Robot robot = LoadUrdf(Iiwa()).value();
  EXPECT_EQ(robot.name, "iiwa7");
  ASSERT_EQ(robot.joints.size(), 7u);
  ASSERT_EQ(robot.links.size(), 8u);
  EXPECT_NEAR(robot.joints[0].X_PJ.translation().z(), 0.1575, 1e-12);
  EXPECT_EQ(robot.joints[1].axis, Eigen::Vector3d::UnitY());
  EXPECT_EQ(robot.joints[3].axis, -Eigen::Vector3d::UnitY());
  EXPECT_NEAR(robot.joints[6].upper_rad, 175 * std::numbers::pi / 180, 1e-6);
  EXPECT_NEAR(robot.joints[0].effort_nm, 176, 1e-12);
  EXPECT_NEAR(robot.X_LT.translation().z(), 0.125, 1e-12);  // the fixed joints to the hand and its tool point
  ASSERT_EQ(robot.fingers.size(), 2u);
  EXPECT_EQ(robot.fingers[1].axis, -robot.fingers[0].axis);
  EXPECT_NEAR(robot.fingers[0].upper_m, 0.062, 1e-12);
  EXPECT_NEAR(robot.fingers[0].effort_n, 140, 1e-12);
  EXPECT_NEAR(robot.links[7].mass_kg, 0.7, 1e-12);  // the hand folded into link7
  EXPECT_EQ(robot.links[7].shapes.size(), 2u);
  EXPECT_NEAR(robot.links[1].mass_kg, 4.0, 1e-12);
  ASSERT_EQ(robot.links[1].shapes.size(), 1u);
  EXPECT_EQ(robot.links[1].shapes[0].kind, RobotShape::kCylinder);
  EXPECT_NEAR(robot.links[1].shapes[0].size.y(), 0.2025, 1e-12);
}

TEST(RobotTest, BadFilesAreNamed) {
  EXPECT_EQ(LoadUrdf("missing.urdf").status().message(), "missing.urdf: cannot open: No such file or directory");
  const std::string path = testing::TempDir() + "/bad.urdf";
  ASSERT_TRUE(WriteFile(path, "<robot name='x'><link name='a'/></robot>").ok());
  EXPECT_EQ(LoadUrdf(path).status().message(), path + ": the robot has no revolute joints");
  ASSERT_TRUE(WriteFile(path, "<robot>").ok());
  EXPECT_EQ(LoadUrdf(path).status().message(), path + ": not a valid URDF robot (urdfdom could not parse it)");
}

}  // namespace
}  // namespace els
