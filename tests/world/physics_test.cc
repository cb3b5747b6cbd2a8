#include "world/physics.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(PhysicsTest, AnObjectOnTheGroundStaysPut) {
  Scene scene({MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 1, 2, 0.3)});
  StatusOr<SettleResult> r = Settle(scene, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_LT(r->objects[0].displacement_m, 2e-3);
  EXPECT_FALSE(r->objects[0].tipped);
  EXPECT_TRUE(r->at_rest());
}

TEST(PhysicsTest, AnObjectInTheAirFallsToTheGround) {
  Object o = MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kSmall, Material::kMetal, 0, 0, 0);
  o.box.center.z() += 1.0;
  StatusOr<SettleResult> r = Settle(Scene({o}), {});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->objects[0].box.center.z(), 0.35, 5e-3);
  EXPECT_NEAR(r->objects[0].displacement_m, 1.0, 2e-2);
}

TEST(PhysicsTest, ACubeOnASphereFallsOff) {
  const Object sphere = MakeObject(Shape::kSphere, Color::kGray, SizeClass::kLarge, Material::kRubber, 0, 0, 0);
  Object cube = MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, 0.15, 0, 0);
  cube.box.center.z() = 2 * 0.7 + cube.box.half_extents.z();
  StatusOr<SettleResult> r = Settle(Scene({sphere, cube}), {});
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->objects[1].box.center.z(), 1.0) << "the cube should have slid off the sphere";
}

TEST(PhysicsTest, SameSceneSameResult) {
  Object o = MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kMetal, 0, 0, 0.4);
  o.box.center.z() += 0.5;
  StatusOr<SettleResult> a = Settle(Scene({o}), {}), b = Settle(Scene({o}), {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->objects[0].box, b->objects[0].box);
}

TEST(PhysicsTest, RejectsBadDurations) {
  SettleOptions options;
  options.seconds = 0;
  EXPECT_EQ(Settle(Scene(), options).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace els
