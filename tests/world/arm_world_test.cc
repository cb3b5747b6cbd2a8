#include "world/arm_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "world/attributes.h"

namespace els {
namespace {

Robot Iiwa() { return LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value(); }

Object Make(Shape shape, SizeClass size, Color color, const Eigen::Vector3d& at) {
  Object o;
  o.shape = shape;
  o.size = size;
  o.color = color;
  o.material = Material::kRubber;
  o.box.half_extents = HalfExtents(shape, size);
  o.box.center = at;
  o.box.center.z() = o.box.half_extents.z();
  return o;
}

ArmSetup ArmAt(int held) {
  ArmSetup setup;
  setup.X_WB.translation() = Eigen::Vector3d(0, 0.55, 0);
  setup.X_WB.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  setup.q = Eigen::VectorXd::Zero(7);
  setup.q << 0, 0.825, 0, -1.668, 0, 0.648, 0;  // the tool 0.2 m above the origin, pointing down
  setup.held = held;
  return setup;
}

Scene CubeAndBowl() {
  return Scene({Make(Shape::kCube, SizeClass::kSmall, Color::kRed, {0, 0, 0}),
                Make(Shape::kBowl, SizeClass::kLarge, Color::kGreen, {0, -2.2, 0})});
}

TEST(ArmWorldTest, TheArmHoldsItsPostureAgainstGravity) {
  auto world = ArmWorld::Create(Iiwa(), CubeAndBowl(), ArmAt(-1)).value();
  const Eigen::Vector3d start = world->ToolPose().translation();
  EXPECT_LT((start - Eigen::Vector3d(0, 0, 0.2)).norm(), 0.001);
  EXPECT_LT((world->ToolPose().linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.001);
  world->Step(240);
  EXPECT_LT((world->ToolPose().translation() - start).norm(), 0.005);
  EXPECT_LT((world->JointPositions() - ArmAt(-1).q).cwiseAbs().maxCoeff(), 0.01);
  // The objects rest on the table where they were.
  EXPECT_NEAR(world->ObjectPosition(0).z(), 0.035, 0.003);
  EXPECT_LT(world->MaxObjectSpeed(), 0.01);
}

TEST(ArmWorldTest, TheGraspHoldsTheCubeThroughAFastMotion) {
  auto world = ArmWorld::Create(Iiwa(), CubeAndBowl(), ArmAt(0)).value();
  ASSERT_EQ(world->held(), 0);
  auto offset = [&] { return world->ToolPose().inverse() * world->ObjectPosition(0); };
  const Eigen::Vector3d held_at = offset();
  Eigen::VectorXd q = ArmAt(0).q;
  q[0] += 0.4;  // a swing of the base joint and the elbow at full speed
  q[3] += 0.3;
  world->SetJointTargets(q);
  double worst = 0;
  for (int k = 0; k < 240; ++k) {
    world->Step(1);
    worst = std::max(worst, (offset() - held_at).norm());
  }
  EXPECT_GT((world->JointPositions() - ArmAt(0).q).norm(), 0.45);  // it did move
  EXPECT_LT(worst, 0.005);
  EXPECT_GT(world->ObjectPosition(0).z(), 0.1);  // still in the air
  world->Release();
  world->Step(480);
  EXPECT_NEAR(world->ObjectPosition(0).z(), 0.035, 0.005);  // fell to the table
}

TEST(ArmWorldTest, TheFingersCloseOnlyOnAnObjectBetweenThem) {
  auto world = ArmWorld::Create(Iiwa(), CubeAndBowl(), ArmAt(-1)).value();
  Status far = world->Grip(0);
  EXPECT_EQ(far.code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(far.message().find("is not between the fingers"), std::string::npos) << far.message();
  Status wide = world->Grip(1);
  EXPECT_NE(wide.message().find("140 mm wide"), std::string::npos) << wide.message();
  EXPECT_EQ(world->held(), -1);
}

TEST(ArmWorldTest, BadSetupsAreRefused) {
  ArmSetup setup = ArmAt(-1);
  setup.q = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(ArmWorld::Create(Iiwa(), CubeAndBowl(), setup).status().code(), StatusCode::kInvalidArgument);
  setup = ArmAt(5);
  EXPECT_EQ(ArmWorld::Create(Iiwa(), CubeAndBowl(), setup).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace els
