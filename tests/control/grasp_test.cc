#include "control/grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/ik.h"
#include "control/table_world.h"
#include "world/attributes.h"

namespace els {
namespace {

struct Fixture {
  Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  KinematicChain chain = ChainOf(robot);

  // The table with `o` on it at (1, 0) and the tool 20 cm over the origin.
  std::unique_ptr<ArmWorld> WorldWith(const Object& o) const {
    ArmSetup setup = TableArmSetup();
    setup.q = Eigen::VectorXd(7);
    setup.q << 0, 0.8, 0, -1.6, 0, 0.7, 0;
    Eigen::Vector4d start(0, 0, 0.2, M_PI / 2);
    setup.q = SolvePoseIk(chain, setup.X_WB.inverse() * ToolDown(start), setup.q, ToolIkOptions()).value().q;
    return ArmWorld::Create(robot, Scene({o}), setup).value();
  }
};

Object Make(Shape shape, SizeClass size, Material material, double yaw) {
  Object o = MakeObject(shape, Color::kBlue, size, material, 1, 0, yaw);
  return o;
}

// Friction alone: each solid is picked from its box, then carried through a
// fast swing of the base joint, without slipping in the fingers.
TEST(GraspTest, PicksEachSolidAndHoldsItThroughAFastSwing) {
  Fixture f;
  for (Shape shape : {Shape::kCube, Shape::kCylinder, Shape::kSphere})
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      const Object o = Make(shape, size, size == SizeClass::kLarge ? Material::kMetal : Material::kRubber, 0.4);
      SCOPED_TRACE(o.Description());
      auto world = f.WorldWith(o);
      world->Step(24);
      ToolController tool(*world, f.chain, 0);
      StatusOr<GraspReport> grasp = Pick(tool, world->CurrentScene().object(0).box, {}, {});
      ASSERT_TRUE(grasp.ok()) << grasp.status().message();
      EXPECT_TRUE(grasp->held) << grasp->verdict;
      EXPECT_EQ(world->held(), 0);
      const Eigen::Vector3d lifted = world->ObjectPosition(0);
      EXPECT_GT(lifted.z(), o.box.center.z() * kTableScale + 0.04);  // it came up with the hand
      auto offset = [&] { return world->ToolPose().inverse() * world->ObjectPosition(0); };
      const Eigen::Vector3d held_at = offset();
      const Eigen::VectorXd before = world->JointPositions();
      Eigen::VectorXd q = before;
      q[0] += 0.5;
      world->SetJointTargets(q);
      double worst = 0;
      for (int k = 0; k < 240; ++k) {
        world->Step(1);
        worst = std::max(worst, (offset() - held_at).norm());
      }
      EXPECT_GT((world->JointPositions() - before).norm(), 0.45);  // it did swing
      EXPECT_LT(worst, 0.005);
      EXPECT_EQ(world->held(), 0);
    }
}

// The fingers close across the narrower side, at the box's yaw.
TEST(GraspTest, ClosesAcrossTheNarrowerSide) {
  Fixture f;
  Object o = Make(Shape::kCube, SizeClass::kSmall, Material::kRubber, 0.3);
  o.box.half_extents.x() = 0.6;  // long along its own x
  auto world = f.WorldWith(o);
  const GraspPlan plan = PlanGrasp(*world, o.box, M_PI / 2).value();
  EXPECT_NEAR(std::remainder(plan.grasp[3] - (0.3 + M_PI / 2), M_PI), 0, 1e-9);
  EXPECT_NEAR(plan.opening_m, 2 * 0.35 * kTableScale + 0.02, 1e-9);
  EXPECT_NEAR(plan.grasp[2], 0.35 * kTableScale, 1e-9);  // at its centre
}

// Wider than the open fingers leave room for: refused before the arm moves.
TEST(GraspTest, RefusesWhatIsTooWideBeforeContact) {
  Fixture f;
  Object o = Make(Shape::kCube, SizeClass::kLarge, Material::kRubber, 0);
  o.box.half_extents << 0.9, 0.9, 0.5;  // 12.6 cm across
  auto world = f.WorldWith(o);
  const Eigen::VectorXd q = world->JointPositions();
  ToolController tool(*world, f.chain, 0);
  StatusOr<GraspReport> grasp = Pick(tool, o.box, {}, {});
  ASSERT_FALSE(grasp.ok());
  EXPECT_NE(grasp.status().message().find("126 mm across its narrower side; the fingers open to 124 mm"),
            std::string::npos)
      << grasp.status().message();
  EXPECT_EQ(world->JointPositions(), q);
}

// A box where nothing stands: the fingers close on air, and the hand says so.
TEST(GraspTest, AMissIsSeen) {
  Fixture f;
  const Object o = Make(Shape::kCube, SizeClass::kSmall, Material::kRubber, 0);
  auto world = f.WorldWith(o);
  Box elsewhere = o.box;
  elsewhere.center.x() = -1.5;
  ToolController tool(*world, f.chain, 0);
  StatusOr<GraspReport> grasp = Pick(tool, elsewhere, {}, {});
  ASSERT_TRUE(grasp.ok()) << grasp.status().message();
  EXPECT_FALSE(grasp->held);
  EXPECT_EQ(grasp->verdict, "the fingers closed on nothing");
}

}  // namespace
}  // namespace els
