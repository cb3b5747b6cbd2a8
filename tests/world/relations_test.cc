#include "world/relations.h"

#include <gtest/gtest.h>

namespace els {
namespace {

Object At(Shape shape, SizeClass size, double x, double y) {
  return MakeObject(shape, Color::kRed, size, Material::kRubber, x, y, 0);
}

TEST(RelationsTest, DirectionsNeedTheMargin) {
  const Object a = At(Shape::kCube, SizeClass::kSmall, -1, 0.1);
  const Object b = At(Shape::kCube, SizeClass::kSmall, 0, 0);
  EXPECT_TRUE(Holds("left", a, b));
  EXPECT_TRUE(Holds("right", b, a));
  EXPECT_FALSE(Holds("behind", a, b));  // 0.1 m is inside the 0.2 m margin
  EXPECT_FALSE(Holds("front", a, b));
  EXPECT_TRUE(Holds("behind", a, b, 0.05));
  EXPECT_TRUE(Holds("left-behind", a, b, 0.05));
  EXPECT_FALSE(Holds("left-front", a, b, 0.05));
  EXPECT_FALSE(Holds("sideways", a, b));
}

TEST(RelationsTest, EveryPairOfAGeneratedLayoutHasLeftOrRightAndFrontOrBehind) {
  Scene scene({At(Shape::kCube, SizeClass::kSmall, -2, 1), At(Shape::kSphere, SizeClass::kLarge, 1, -1),
               At(Shape::kCylinder, SizeClass::kSmall, 2.5, 2)});
  EXPECT_EQ(RelationsBetween(scene, 0, 1), (std::vector<std::string>{"left", "behind", "left-behind"}));
  EXPECT_EQ(RelationsBetween(scene, 1, 2), (std::vector<std::string>{"left", "front", "left-front"}));
}

TEST(RelationsTest, InNeedsABowlLargeEnough) {
  Object bowl = At(Shape::kBowl, SizeClass::kLarge, 0, 0);
  Object small_ball = At(Shape::kSphere, SizeClass::kSmall, 0.1, 0);
  small_ball.box.center.z() = 0.2;  // sunk into the bowl
  Object large_cube = At(Shape::kCube, SizeClass::kLarge, 0, 0);
  EXPECT_TRUE(Holds("in", small_ball, bowl));
  EXPECT_FALSE(Holds("in", large_cube, bowl));  // its corners reach past the rim
  EXPECT_FALSE(Holds("in", bowl, At(Shape::kCube, SizeClass::kLarge, 0, 0)));
  EXPECT_FALSE(Holds("in", At(Shape::kBowl, SizeClass::kSmall, 0, 0), bowl));
}

TEST(RelationsTest, OnNeedsContactAndOverlap) {
  const Object base = At(Shape::kCube, SizeClass::kLarge, 0, 0);
  Object top = At(Shape::kCube, SizeClass::kSmall, 0.3, 0);
  top.box.center.z() = 1.4 + 0.35;
  EXPECT_TRUE(Holds("on", top, base));
  EXPECT_FALSE(Holds("on", base, top));
  top.box.center.x() = 3;
  EXPECT_FALSE(Holds("on", top, base));
}

}  // namespace
}  // namespace els
