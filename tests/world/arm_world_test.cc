#include "world/arm_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "world/attributes.h"

namespace els {
namespace {

Robot Iiwa() { return LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value(); }

Object Make(Shape shape, SizeClass size, Material material, const Eigen::Vector3d& at) {
  Object o;
  o.shape = shape;
  o.size = size;
  o.color = Color::kRed;
  o.material = material;
  o.box.half_extents = HalfExtents(shape, size);
  o.box.center = at;
  o.box.center.z() = o.box.half_extents.z();
  return o;
}

ArmSetup ArmAt(int held) {
  ArmSetup setup;
  setup.scale_m = 0.07;
  setup.X_WB.translation() = Eigen::Vector3d(0, 0.55, 0);
  setup.X_WB.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  setup.q = Eigen::VectorXd::Zero(7);
  setup.q << 0, 0.825, 0, -1.668, 0, 0.648, 0;  // the tool 0.12 m above the origin, pointing down
  setup.held = held;
  return setup;
}

Scene ObjectAndBowl(const Object& o) {
  return Scene({o, Make(Shape::kBowl, SizeClass::kLarge, Material::kRubber, {0, -2.2, 0})});
}
Scene CubeAndBowl() { return ObjectAndBowl(Make(Shape::kCube, SizeClass::kSmall, Material::kRubber, {0, 0, 0})); }

TEST(ArmWorldTest, ReadsTheHand) {
  auto world = ArmWorld::Create(Iiwa(), CubeAndBowl(), ArmAt(-1)).value();
  EXPECT_NEAR(world->MaxFingerGap(), 0.124, 1e-9);
  EXPECT_NEAR(world->FingerGap(), 0.124, 1e-6);  // wide open
  EXPECT_NEAR(world->FingerReach(), 0.02, 1e-9);
  EXPECT_NEAR(world->PalmGap(), 0.06, 1e-9);
  int fingers = 0;
  for (const ArmShape& s : world->Shapes()) fingers += s.finger;
  EXPECT_EQ(fingers, 2);
}

TEST(ArmWorldTest, TheArmHoldsItsPostureAgainstGravity) {
  auto world = ArmWorld::Create(Iiwa(), CubeAndBowl(), ArmAt(-1)).value();
  const Eigen::Vector3d start = world->ToolPose().translation();
  EXPECT_LT((start - Eigen::Vector3d(0, 0, 0.12)).norm(), 0.002);
  EXPECT_LT((world->ToolPose().linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.002);
  world->Step(240);
  EXPECT_LT((world->ToolPose().translation() - start).norm(), 0.005);
  EXPECT_LT((world->JointPositions() - ArmAt(-1).q).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_NEAR(world->ObjectPosition(0).z(), 0.0245, 0.003);  // the cube rests on the table
  EXPECT_LT(world->MaxObjectSpeed(), 0.01);
  EXPECT_EQ(world->held(), -1);
}

// Friction alone holds each solid, light or heavy, through a swing of the
// base joint and the elbow at full speed; opening the fingers drops it.
TEST(ArmWorldTest, FrictionHoldsEachSolidThroughAFullSpeedSwing) {
  for (Shape shape : {Shape::kCube, Shape::kCylinder, Shape::kSphere})
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge})
      for (Material material : {Material::kRubber, Material::kMetal}) {
        const Object o = Make(shape, size, material, {0, 0, 0});
        SCOPED_TRACE(o.Description());
        ArmSetup setup = ArmAt(0);
        setup.finger_force = size == SizeClass::kSmall ? 40 : 140;
        auto world = ArmWorld::Create(Iiwa(), ObjectAndBowl(o), setup).value();
        ASSERT_EQ(world->held(), 0);
        auto offset = [&] { return world->ToolPose().inverse() * world->ObjectPosition(0); };
        const Eigen::Vector3d held_at = offset();
        Eigen::VectorXd q = ArmAt(0).q;
        q[0] += 0.6;
        q[3] += 0.3;
        world->SetJointTargets(q);
        double worst = 0;
        for (int k = 0; k < 360; ++k) {
          world->Step(1);
          worst = std::max(worst, (offset() - held_at).norm());
        }
        EXPECT_GT((world->JointPositions() - ArmAt(0).q).norm(), 0.6);  // it did move
        EXPECT_LT(worst, 0.005);
        EXPECT_EQ(world->held(), 0);
        world->SetFingers(world->MaxFingerGap());
        world->Step(480);
        EXPECT_EQ(world->held(), -1);
        EXPECT_LT(world->ObjectPosition(0).z(), 0.06);  // fell to the table
      }
}

TEST(ArmWorldTest, BadSetupsAreRefused) {
  ArmSetup setup = ArmAt(-1);
  setup.q = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(ArmWorld::Create(Iiwa(), CubeAndBowl(), setup).status().code(), StatusCode::kInvalidArgument);
  setup = ArmAt(5);
  EXPECT_EQ(ArmWorld::Create(Iiwa(), CubeAndBowl(), setup).status().code(), StatusCode::kInvalidArgument);
  setup = ArmAt(0);
  setup.scale_m = 0.1;  // a large cube is 14 cm wide; the fingers open to 12.4 cm
  const Scene wide({Make(Shape::kCube, SizeClass::kLarge, Material::kRubber, {0, 0, 0})});
  EXPECT_NE(ArmWorld::Create(Iiwa(), wide, setup).status().message().find("too wide"), std::string::npos);
}

}  // namespace
}  // namespace els
