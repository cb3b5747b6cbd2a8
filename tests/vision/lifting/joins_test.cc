#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// Seen from 60 degrees, a small metal object's lit top and shaded side are
// two regions of the image; joined (they share a hue, and one shape fits
// them together better), the object is lifted whole.
TEST(LiftingJoinsTest, AMetalObjectsTopAndSideAreOneObject) {
  for (Color color : {Color::kRed, Color::kGreen})
    for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
      const Scene scene = AsSmallAsInClevr(MakeObject(shape, color, SizeClass::kSmall, Material::kMetal, 0.3, 0.2, 0.4));
      const Frame frame = RenderView(scene, 180, 60);
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), shape == Shape::kCylinder ? 0.65 : 0.75) << scene.object(0).Description();
    }
}

// With light falling off across the ground, a gray cylinder's lit top has
// the gray that the ground has elsewhere in its row, so the top is taken for
// ground at first; no gentle step joins it to the rest of the ground, and
// with it the cylinder fits far better.
TEST(LiftingJoinsTest, AnObjectsFaceOfTheGroundsColourIsTheObjects) {
  for (double azimuth : {90.0, 180.0}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kCylinder, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0));
    RenderStyle style;
    style.light_gradient = Eigen::Vector2f(-0.08f, -0.08f);
    TheRenderer().SetStyle(style);
    const Frame frame = RenderView(scene, azimuth, 20);
    TheRenderer().SetStyle(RenderStyle{});
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.7) << "from azimuth " << azimuth;
  }
}

// The joins stage never leaves more regions than it found, and a region it
// joins into another is emptied.
TEST(LiftingJoinsTest, TheStageOnlyJoins) {
  for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(shape, Color::kRed, SizeClass::kSmall, Material::kMetal, 0.3, 0.2, 0.4));
    const Frame frame = RenderView(scene, 180, 60);
    Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
    RunThrough(lifter, Through::kCuts);
    const int before = RegionsOf(lifter, 1);
    lifter.JoinParts();
    EXPECT_LE(RegionsOf(lifter, 1), before);
    for (size_t k = 0; k < lifter.regions().size(); ++k)
      if (lifter.regions()[k].pixels == 0) {
        EXPECT_FALSE(std::isfinite(lifter.fits()[k].miss));
      }
    const auto [share, k] = HeldBy(frame, lifter, 0);
    EXPECT_GT(share, 0.85) << Name(shape);
    EXPECT_TRUE(std::isfinite(lifter.fits()[static_cast<size_t>(k)].miss));
  }
}

}  // namespace
}  // namespace els
