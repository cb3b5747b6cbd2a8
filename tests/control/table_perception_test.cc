#include "control/table_perception.h"

#include <gtest/gtest.h>

#include "control/table_world.h"
#include "control/tool_control.h"
#include "vision/renderer.h"
#include "world/intersection.h"

namespace els {
namespace {

// Seen from the robot's camera, the held cube is found under the tool and
// cut out of the map; the bowl and a distractor are proposed, the cube not.
TEST(TablePerceptionTest, TheHeldCubeIsFoundUnderTheToolAndTheRestProposed) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  auto world = MakeTableWorld(robot, chain, {5, 1}).value();
  world->Step(24);
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const Scene scene = world->CurrentScene();
  Frame frame;
  ASSERT_TRUE(renderer->Render(scene, RobotCamera(), frame).ok());
  FeatureMap map(RobotMapGrid());
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  StatusOr<TableSight> sight = SeeTable(map, HandOf(*world));
  ASSERT_TRUE(sight.ok()) << sight.status().message();
  const Box& cube = scene.object(0).box;
  EXPECT_LT((sight->held.center - cube.center).norm(), 0.2) << sight->held.center.transpose();
  EXPECT_GT(Iou3d(sight->held, cube), 0.5);
  EXPECT_GT(sight->held_features.size(), 0);
  for (size_t i = 1; i < scene.size(); ++i) {
    double best = 0;
    for (const Proposal& p : sight->proposals) best = std::max(best, Iou3d(p.box, scene.object(i).box));
    EXPECT_GT(best, 0.5) << scene.object(i).Description();
  }
  for (const Proposal& p : sight->proposals) EXPECT_LT(Iou3d(p.box, cube), 0.1) << "the held cube was proposed";
}

// Fingers that feel something the camera does not see: an error, not a box;
// an empty hand needs no held box.
TEST(TablePerceptionTest, AnEmptyMapHoldsNothing) {
  FeatureMap map(RobotMapGrid());
  HandView hand{true, Eigen::Vector3d(0, 0, 2), 0, 1.7, 0.85};
  EXPECT_FALSE(SeeTable(map, hand).ok());
  hand.holding = false;
  StatusOr<TableSight> sight = SeeTable(map, hand);
  ASSERT_TRUE(sight.ok());
  EXPECT_FALSE(sight->holding);
  EXPECT_TRUE(sight->proposals.empty());
}

}  // namespace
}  // namespace els
