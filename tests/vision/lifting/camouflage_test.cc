#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// Seen from azimuth 0, a small gray cylinder's or cube's lit side has the
// ground's gray, and the ground grows over it: what is left of the object is
// its top and a dark edge. Fitted where the ground may hide its foot and sides,
// the shape's silhouette takes back its side.
TEST(LiftingCamouflageTest, AGrayObjectsSideOfTheGroundsGrayIsTheObjects) {
  for (const auto& [shape, elevation] : {std::pair(Shape::kCylinder, 20.0), std::pair(Shape::kCylinder, 40.0),
                                         std::pair(Shape::kCube, 20.0)}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0));
    const Frame frame = RenderView(scene, 0, elevation);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6) << Name(shape) << " from elevation " << elevation;
  }
}

// A small gray cylinder or cube seen from above, from each of four azimuths:
// where its lit side has grown into the ground, its region is its top and a
// dark side, which can be darker than the ground on the whole: half of its
// pixels brighter than the ground will do, and it may be up to
// max_camouflage of the silhouette camouflage fits.
TEST(LiftingCamouflageTest, AGrayObjectSeenFromAboveIsLiftedFromAnyAzimuth) {
  for (double azimuth : {0.0, 90.0, 180.0, 270.0})
    for (double elevation : {40.0, 60.0})
      for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
        const Scene scene =
            AsSmallAsInClevr(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0.46));
        const Frame frame = RenderView(scene, azimuth, elevation);
        FeatureMap map;
        ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
        EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6)
            << Name(shape) << " from azimuth " << azimuth << ", elevation " << elevation;
      }
}

// Seen from azimuth 0, a large gray cube's sides have the ground's gray and
// no edge shows where they meet it: its region is its top face alone. That
// face, whole, fixes where the cube stands.
TEST(LiftingCamouflageTest, AGrayCubeIsLiftedFromItsTopFaceAlone) {
  for (double elevation : {20.0, 40.0}) {
    const Scene scene =
        AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kGray, SizeClass::kLarge, Material::kRubber, 0.25, 0.35, 4.68));
    const Frame frame = RenderView(scene, 0, elevation);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6) << "from elevation " << elevation;
  }
}

// The camouflage stage alone: the small gray cylinder above, its lit side
// taken for ground, is its top and a dark edge until the stage takes back
// the ground its silhouette covers; the region then fits better.
TEST(LiftingCamouflageTest, TheStageGivesAGrayObjectItsSideBack) {
  const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kCylinder, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = RenderView(scene, 0, 20);
  Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
  RunThrough(lifter, Through::kFit);
  const auto [share, k] = HeldBy(frame, lifter, 0);
  ASSERT_GE(k, 0);
  const Region before = lifter.regions()[static_cast<size_t>(k)];
  const double miss = lifter.fits()[static_cast<size_t>(k)].miss;
  lifter.FindCamouflaged();
  const Region after = lifter.regions()[static_cast<size_t>(k)];
  EXPECT_GT(after.pixels, before.pixels);
  EXPECT_LT(lifter.fits()[static_cast<size_t>(k)].miss, miss);
  EXPECT_GT(HeldBy(frame, lifter, 0).first, share);
}

}  // namespace
}  // namespace els
