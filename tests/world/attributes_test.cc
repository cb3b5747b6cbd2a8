#include "world/attributes.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(AttributesTest, NamesParseBackToTheSameValue) {
  for (const std::string& n : ShapeNames()) EXPECT_EQ(Name(*ParseShape(n)), n);
  for (const std::string& n : ColorNames()) EXPECT_EQ(Name(*ParseColor(n)), n);
  for (const std::string& n : SizeNames()) EXPECT_EQ(Name(*ParseSize(n)), n);
  for (const std::string& n : MaterialNames()) EXPECT_EQ(Name(*ParseMaterial(n)), n);
  EXPECT_EQ(ColorNames().size(), 8u);
  EXPECT_FALSE(ParseColor("grey").has_value());  // synonyms belong to the lexicon, not here
}

TEST(AttributesTest, ClevrColoursAndSizes) {
  EXPECT_EQ(Rgb(Color::kRed), Eigen::Vector3i(173, 35, 35));
  EXPECT_EQ(Rgb(Color::kYellow), Eigen::Vector3i(255, 238, 51));
  EXPECT_DOUBLE_EQ(Radius(SizeClass::kLarge), 0.7);
  EXPECT_DOUBLE_EQ(Radius(SizeClass::kSmall), 0.35);
}

TEST(AttributesTest, HalfExtentsFollowClevrScaling) {
  EXPECT_EQ(HalfExtents(Shape::kCube, SizeClass::kLarge), Eigen::Vector3d(0.7, 0.7, 0.7));
  EXPECT_EQ(HalfExtents(Shape::kSphere, SizeClass::kSmall), Eigen::Vector3d(0.35, 0.35, 0.35));
  EXPECT_EQ(HalfExtents(Shape::kBowl, SizeClass::kLarge), Eigen::Vector3d(0.7, 0.7, 0.35));
}

}  // namespace
}  // namespace els
