#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// Two objects of one colour, one partly behind the other, make one region
// of the image; the nearer one's silhouette peels the farther one off it.
TEST(LiftingCutsTest, ObjectsOfOneColourOneBehindTheOtherAreTwo) {
  for (double x : {0.8, -0.8}) {
    const std::array<double, 2> best =
        LiftBehindACylinder(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 0.5, 0));
    EXPECT_GT(best[0], 0.5) << "the cylinder, with the sphere at x " << x;
    EXPECT_GT(best[1], 0.5) << "the sphere at x " << x;
  }
}

// A sphere behind a cylinder of its colour on either side: the cylinder's
// silhouette peels both off, each a part of its own.
TEST(LiftingCutsTest, TwoObjectsBehindOneOfTheirColourAreEachOne) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
  for (double x : {0.8, -0.8}) scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 0.5, 0));
  const Frame frame = RenderView(scene, 0, 30);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  for (int i = 0; i < 3; ++i) EXPECT_GT(BestIou(proposals, scene.object(i)), 0.5) << scene.object(i).Description();
}

// A small yellow cube before a large one, seen from 12° (as in a training
// scene): the two make one region, and the large one's silhouette covers it
// badly. The region is cut across the row where the small cube's lit top
// steps from the large one's shaded side, not peeled along the large cube's
// silhouette (which would lose the small cube).
TEST(LiftingCutsTest, ASmallCubeBeforeALargeOneOfItsColourIsCutFromIt) {
  for (double x : {2.3, 2.5, 2.7}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCube, Color::kYellow, SizeClass::kLarge, Material::kRubber, 2.96, -2.98, 0.35));
    scene.Add(MakeObject(Shape::kCube, Color::kYellow, SizeClass::kSmall, Material::kMetal, x, 0.1, 5.83));
    AddFramingSpheres(scene);
    const Frame frame = RenderView(scene, 180, 12);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(1)), 0.5) << "the small cube at x " << x;
  }
}

// A large sphere whose foot a nearer cube hides, with a small cube of the
// sphere's colour behind it on either side: the two make one region, and the
// silhouette that peels the sphere off stands below the region's lowest row
// (feet are searched down to half the region's height below it).
TEST(LiftingCutsTest, ASilhouettePeelsOffAnObjectWhoseFootIsHidden) {
  for (double x : {-0.9, 0.9}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, -1.6, 0.3));
    scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, 0.5, 0));
    scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 1.6, 0.2));
    const Frame frame = RenderView(scene, 0, 30);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    const std::vector<Proposal> proposals = ProposeBoxes(map);
    for (int i = 0; i < 3; ++i)
      EXPECT_GT(BestIou(proposals, scene.object(i)), 0.5) << scene.object(i).Description() << ", the small cube at x " << x;
  }
}

// The cuts stage alone: a blue sphere behind a blue cylinder is one region
// with it until the stage parts them.
TEST(LiftingCutsTest, TheStagePartsTwoObjectsOfOneRegion) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
  scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kRubber, 0.8, 0.5, 0));
  const Frame frame = RenderView(scene, 0, 30);
  Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
  RunThrough(lifter, Through::kCamouflage);
  ASSERT_EQ(HeldBy(frame, lifter, 0).second, HeldBy(frame, lifter, 1).second);  // one region
  lifter.CutTouching();
  const int cylinder = HeldBy(frame, lifter, 0).second, sphere = HeldBy(frame, lifter, 1).second;
  EXPECT_NE(cylinder, sphere);
  EXPECT_TRUE(std::isfinite(lifter.fits()[static_cast<size_t>(sphere)].miss));
  EXPECT_EQ(lifter.fits()[static_cast<size_t>(sphere)].kind, kLiftedSphere);
}

}  // namespace
}  // namespace els
