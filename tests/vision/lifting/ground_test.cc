#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

TEST(LiftingGroundTest, ASoftShadowAndLightFallingOffAreGround) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  RenderStyle style;
  style.key = Eigen::Vector3f(0.5f, 1, 0.8f);  // the shadow falls towards the camera's side, in view
  style.shadow = 0.8f;
  style.shadow_blur = 0.2f;
  style.light_gradient = Eigen::Vector2f(0.06f, -0.04f);
  TheRenderer().SetStyle(style);
  const Frame frame = RenderView(scene, 0, 30);
  TheRenderer().SetStyle(RenderStyle{});
  ImageMask guessed;
  const ImageDepth lifted = DepthFromGround(frame.rgb, frame.camera, &guessed);
  const auto [called_object, ground] = CalledObject(frame, guessed, false);
  EXPECT_LT(called_object, 0.01 * ground) << called_object << " of " << ground << " ground pixels";
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, lifted, frame.camera, &guessed).ok());
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  ASSERT_FALSE(proposals.empty());
  EXPECT_GT(Iou3d(proposals[0].box, scene.object(0).box), 0.5) << proposals[0].box.center.transpose();
}

// In a dim render with bevelled cubes, the back edge of a gray cube's top
// face on a ground of nearly its gray is a ramp of blends along the rows, a
// few of 765 brighter each pixel, which the ground would climb into the
// face and the whole cube; it stops at the edge. The styles are two of
// those `dataset generate --style random` draws.
TEST(LiftingGroundTest, TheGroundDoesNotClimbAlongAnEdgeIntoAGrayCube) {
  RenderStyle a;
  a.key = {0.62f, 0.37f, 0.70f}, a.fill = {-0.70f, 0.72f, 0.37f}, a.gains = {1.23f, 1.03f, 0.84f};
  a.ground = 0.2f, a.exposure = 0.45f, a.saturation = 0.84f, a.gamma = 0.85f, a.white = {1.05f, 0.93f, 1.03f};
  a.cube_bevel = 0.13f, a.shadow = 0.63f, a.shadow_blur = 0.24f, a.light_gradient = {0, 0.036f};
  RenderStyle b;
  b.key = {0.71f, 0.23f, 0.66f}, b.fill = {-0.68f, -0.73f, 0.84f}, b.gains = {1.37f, 0.68f, 0.61f};
  b.ground = 0.2f, b.exposure = 0.37f, b.saturation = 0.69f, b.gamma = 0.88f, b.white = {0.99f, 0.95f, 0.98f};
  b.cube_bevel = 0.14f, b.shadow = 0.37f, b.shadow_blur = 0.22f, b.light_gradient = {0.052f, -0.022f};
  const Scene scene =
      AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kGray, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0.46));
  for (const RenderStyle* style : {&a, &b})
    for (double elevation : {40.0, 60.0}) {
      TheRenderer().SetStyle(*style);
      const Frame frame = RenderView(scene, 0, elevation);
      TheRenderer().SetStyle(RenderStyle{});
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.7)
          << "style " << (style == &a ? "a" : "b") << ", elevation " << elevation;
    }
}

// A gray object's shaded sides come within a few levels of the gray ground's
// colour: the ground is seeded only by pixels of its row's median colour
// (within 6 of 765), so a side a little off it stays the object's. (Not so a
// gray sphere: its shading crosses the ground's colour along its outline and
// the ground grows over it in small steps; that is not asked for here.)
TEST(LiftingGroundTest, AGrayObjectsSidesAreNotGround) {
  for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
    for (double azimuth : {90.0, 200.0}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0.4));
      const Frame frame = RenderView(scene, azimuth, 40);
      ImageMask guessed;
      (void)DepthFromGround(frame.rgb, frame.camera, &guessed);
      const auto [called_object, object] = CalledObject(frame, guessed, true);
      EXPECT_GT(called_object, 0.95 * object)
          << scene.object(0).Description() << " from azimuth " << azimuth << ": " << called_object << " of " << object;
    }
  }
}

// The ground stage alone: the ground it finds is the render's ground, at
// its exact depth; the objects' pixels are left to the regions.
TEST(LiftingGroundTest, TheStageFindsTheGroundAtItsExactDepth) {
  const Scene scene = Generated(5, 17);
  const Frame frame = RenderView(scene, 40, 30);
  Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
  lifter.FindGround();
  int ground = 0, found = 0, exact = 0, object = 0, taken = 0;
  for (int v = 0; v < frame.rgb.height; ++v)
    for (int u = 0; u < frame.rgb.width; ++u) {
      const float truth = frame.depth.at(u, v), got = lifter.depth().at(u, v);
      if (truth <= 0) continue;
      if (frame.mask.at(u, v) == 0) {
        ++ground;
        found += got > 0;
        exact += got > 0 && std::abs(got - truth) < 0.01 * truth;
      } else {
        ++object;
        taken += got > 0;
      }
    }
  EXPECT_GT(found, 0.97 * ground) << found << " of " << ground;
  EXPECT_EQ(exact, found);
  EXPECT_LT(taken, 0.05 * object) << taken << " of " << object << " object pixels taken for ground";
}

// A tighter seed tolerance seeds less ground; the options reach the stage.
TEST(LiftingGroundTest, ItsOptionsDecide) {
  const Frame frame = RenderView(Generated(5, 17), 40, 30);
  Lifter strict(frame.rgb, frame.camera, LiftingOptions{.ground_colour_tolerance = -1, .ground_step = -1});
  strict.FindGround();
  for (float d : strict.depth().pixels) ASSERT_EQ(d, 0.0f);  // no seed, no ground
}

}  // namespace
}  // namespace els
