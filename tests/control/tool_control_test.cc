#include "control/tool_control.h"

#include <gtest/gtest.h>

#include <numbers>

#include "control/table_world.h"

namespace els {
namespace {

struct Fixture {
  Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  KinematicChain chain = ChainOf(robot);
  std::unique_ptr<ArmWorld> world = MakeTableWorld(robot, chain, {0, 0}).value();
};

// A displacement moves the tool by about as much, pointing down, and the
// held cube with it; the state is the tool's pose and the cube's position.
TEST(ToolControlTest, ADisplacementMovesTheToolAndTheHeldCube) {
  Fixture f;
  f.world->Step(24);
  ToolController tool(*f.world, f.chain, 0);
  const Eigen::VectorXd before = tool.State();
  ASSERT_EQ(before.size(), kStateSize);
  const Eigen::Vector4d u(0.02, -0.01, 0.01, 0.1);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(tool.Apply(u).ok());
  tool.Wait(5);
  const Eigen::VectorXd after = tool.State();
  EXPECT_NEAR(after[0] - before[0], 0.10, 0.01);
  EXPECT_NEAR(after[1] - before[1], -0.05, 0.01);
  EXPECT_NEAR(after[2] - before[2], 0.05, 0.01);
  EXPECT_NEAR(after[3] - before[3], 0.5, 0.05);
  EXPECT_NEAR(after[4] - before[4], 0.10, 0.015);  // the cube went along
  EXPECT_LT(f.world->ToolPose().linear()(2, 2), -0.99);  // still pointing down
  EXPECT_TRUE(tool.command().head<3>().isApprox(before.head<3>() + 5 * u.head<3>(), 1e-9));
}

// A pose out of reach is refused, naming it, and the command stays.
TEST(ToolControlTest, AnUnreachablePoseIsRefusedAndTheCommandStays) {
  Fixture f;
  ToolController tool(*f.world, f.chain, 0);
  const Eigen::Vector4d command = tool.command();
  const Status s = tool.Apply(Eigen::Vector4d(3.0, 0, 0, 0));
  ASSERT_EQ(s.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(s.message().find("the arm cannot put its tool at"), std::string::npos) << s.message();
  EXPECT_EQ(tool.command(), command);
  EXPECT_FALSE(tool.Reach(Eigen::Vector4d(3.0, 0, 0.5, 0)).ok());
}

TEST(ToolControlTest, ToolYawIsTheHeadingOfItsXAxis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  EXPECT_NEAR(ToolYaw(X), 0.7, 1e-12);
}

}  // namespace
}  // namespace els
