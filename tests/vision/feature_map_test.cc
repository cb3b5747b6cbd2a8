#include "vision/feature_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/render_helpers.h"

namespace els {
namespace {

TEST(FeatureMapTest, ARenderedCubeIsSurfaceInFrontFreeAboveUnknownInside) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = RenderView(scene, 0, 30);  // looks along +y: sees the cube's front face (y = -0.5)
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  EXPECT_EQ(map.views(), 1);
  const size_t front = VoxelAt(map, {0.3, 0.2 - 0.7 + 0.01, 0.7});
  EXPECT_TRUE(map.occupied(front));
  EXPECT_GT(map.color(front).x(), 0.4f);  // red
  EXPECT_LT(map.color(front).y(), 0.6f * map.color(front).x());
  EXPECT_FALSE(map.occupied(VoxelAt(map, {0.3, 0.2 - 0.9, 0.7})));
  EXPECT_GT(map.free(VoxelAt(map, {0.3, 0.2 - 0.9, 0.7})), 0);   // in front of it: seen through
  EXPECT_EQ(map.free(VoxelAt(map, {0.3, 0.2, 0.7})), 0);         // inside: never seen
  EXPECT_EQ(map.surface(VoxelAt(map, {0.3, 0.2, 0.7})), 0);
  EXPECT_GT(map.free(VoxelAt(map, {1.5, 0.2, 0.7})), 0);         // beside it
  // A second view from behind sees the back face too.
  const size_t back = VoxelAt(map, {0.3, 0.2 + 0.7 - 0.01, 0.7});
  EXPECT_FALSE(map.occupied(back));
  const Frame behind = RenderView(scene, 180, 30);
  ASSERT_TRUE(map.Fuse(behind.rgb, behind.depth, behind.camera).ok());
  EXPECT_TRUE(map.occupied(back));
  EXPECT_TRUE(map.occupied(front));
}

TEST(FeatureMapTest, BadInputLeavesTheMapAsItWas) {
  Scene scene;
  scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kMetal, 0, 0, 0));
  const Frame frame = RenderView(scene, 30, 40, 64, 48);
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  const FeatureMap::Counts before = map.Count();
  ImageDepth small(32, 24, 1, 1.0f);
  EXPECT_EQ(map.Fuse(frame.rgb, small, frame.camera).message(), "the colour image is 64x48 but the depth image is 32x24");
  Camera other = frame.camera;
  other.width = 80;
  EXPECT_EQ(map.Fuse(frame.rgb, frame.depth, other).message(), "the images are 64x48 but the camera is 80x48");
  ImageDepth nan = frame.depth;
  nan.at(3, 4) = std::nanf("");
  EXPECT_EQ(map.Fuse(frame.rgb, nan, frame.camera).message(), "the depth image has a negative or non-finite value");
  const ImageMask wrong_mask(32, 24, 1);
  EXPECT_EQ(map.Fuse(frame.rgb, frame.depth, frame.camera, &wrong_mask).message(),
            "the mask of guessed depths is not the depth image's size");
  EXPECT_EQ(map.views(), 1);
  EXPECT_EQ(map.Count().occupied, before.occupied);
}

// A view whose object depths are guessed (and here wrong: the cube put 0.5
// further away) adds what nothing measured, but does not carve away the
// measured cube's surface.
TEST(FeatureMapTest, AGuessedDepthDoesNotOverruleAMeasuredOne) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = RenderView(scene, 0, 30);
  ImageDepth wrong = frame.depth;
  ImageMask guessed(frame.mask.width, frame.mask.height, 1);
  for (size_t i = 0; i < wrong.pixels.size(); ++i)
    if (frame.mask.pixels[i] != 0) wrong.pixels[i] += 0.5f, guessed.pixels[i] = 1;
  FeatureMap measured_first, guess_only;
  ASSERT_TRUE(measured_first.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  ASSERT_TRUE(measured_first.Fuse(frame.rgb, wrong, frame.camera, &guessed).ok());
  const size_t front = VoxelAt(measured_first, {0.3, 0.2 - 0.7 + 0.01, 0.7});
  EXPECT_TRUE(measured_first.occupied(front));
  ASSERT_TRUE(guess_only.Fuse(frame.rgb, wrong, frame.camera, &guessed).ok());
  EXPECT_FALSE(guess_only.occupied(front)) << "the guess alone sees through where the cube's face is";
  EXPECT_GT(guess_only.Count().occupied, 1000u) << "the guessed surface, where nothing measured";
  // Measured twice the wrong way, the face is carved: a guess weighs less, not nothing.
  FeatureMap twice;
  ASSERT_TRUE(twice.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  ASSERT_TRUE(twice.Fuse(frame.rgb, wrong, frame.camera).ok());
  ASSERT_TRUE(twice.Fuse(frame.rgb, wrong, frame.camera).ok());
  EXPECT_FALSE(twice.occupied(front));
}

// A guessed depth is a few centimetres off (see MapGrid::guessed_reach_m), so its
// surface reaches further behind it than a measured one's: the cube's face
// is found inside the cube, though not as deep as its middle.
TEST(FeatureMapTest, AGuessedSurfaceReachesFurtherBehindIt) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = RenderView(scene, 0, 30);  // sees the front face, y = -0.5
  ImageMask guessed(frame.mask.width, frame.mask.height, 1);
  for (size_t i = 0; i < guessed.pixels.size(); ++i) guessed.pixels[i] = frame.mask.pixels[i] != 0;
  FeatureMap measured, guess;
  ASSERT_TRUE(measured.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  ASSERT_TRUE(guess.Fuse(frame.rgb, frame.depth, frame.camera, &guessed).ok());
  const Eigen::Vector3d behind(0.3, -0.5 + 0.1, 0.7), deep(0.3, -0.5 + 0.25, 0.7);
  EXPECT_FALSE(measured.occupied(VoxelAt(measured, behind)));
  EXPECT_TRUE(guess.occupied(VoxelAt(guess, behind)));
  EXPECT_GT(guess.color(VoxelAt(guess, behind)).x(), 0.4f);  // the face's red
  EXPECT_FALSE(guess.occupied(VoxelAt(guess, deep)));
  EXPECT_TRUE(guess.occupied(VoxelAt(guess, {0.3, -0.5 + 0.01, 0.7})));
}

TEST(FeatureMapTest, PlyListsEveryOccupiedVoxel) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kGreen, SizeClass::kSmall, Material::kRubber, 0, 0, 0));
  const Frame frame = RenderView(scene, 0, 40, 96, 64);
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  const std::string ply = map.ToPly();
  const size_t occupied = map.Count().occupied;
  ASSERT_GT(occupied, 10u);
  EXPECT_NE(ply.find("element vertex " + std::to_string(occupied) + "\n"), std::string::npos);
  EXPECT_EQ(static_cast<size_t>(std::count(ply.begin(), ply.end(), '\n')), occupied + 11);  // and the header
}

}  // namespace
}  // namespace els
