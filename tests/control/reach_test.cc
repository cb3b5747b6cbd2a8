#include "control/reach.h"

#include <gtest/gtest.h>

#include <string>

#include "control/placement.h"
#include "control/table_world.h"

namespace els {
namespace {

TEST(ReachTest, TheToolReachesTheGoalWorkspaceButNotPastTheBase) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  auto world = MakeTableWorld(robot, chain, TableWorldOptions{0, 0}).value();
  // Where it lets go of a small cube on the table: its half-height, the gap,
  // and the grip's offset above the cube's centre. All of the workspace the
  // goals are drawn in is reached, there and higher up.
  const Scene scene = world->CurrentScene();
  const double grip = world->ToolPose().translation().z() / world->setup().scale_m - scene.object(0).box.center.z();
  const ReachMap map = MeasureReach(chain, world->setup(), 0.35 + kReleaseGap + grip, 0.5, world->JointPositions()).value();
  EXPECT_EQ(map.nx, 17);
  EXPECT_EQ(map.Covered(kWorkspaceLo, kWorkspaceHi), 1.0);
  EXPECT_EQ(MeasureReach(chain, world->setup(), 2.8, 0.5, world->JointPositions()).value().Covered(kWorkspaceLo, kWorkspaceHi),
            1.0);
  // The table beyond the arm's base is out of reach; its edge nearest the
  // viewer is not.
  EXPECT_FALSE(map.At(map.nx / 2, map.ny - 1));
  EXPECT_TRUE(map.At(map.nx / 2, 0));
  EXPECT_GT(map.AreaM2(), 0.1);
  EXPECT_LT(map.AreaM2(), (world->setup().table_hi - world->setup().table_lo).prod() * 0.07 * 0.07);
  EXPECT_FALSE(MeasureReach(chain, world->setup(), 1, 0, world->JointPositions()).ok());
}

}  // namespace
}  // namespace els
