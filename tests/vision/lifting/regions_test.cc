#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// In an anti-aliased image a hard shadow beside an object chains to it
// through the soft edge between them: the shadow's pixels have the
// ground's chromaticity, not the object's hue, and reach the ground through
// each other, so they are trimmed back to ground and the object is lifted
// as it stands. The longer shadows, beyond max_fringe of the region, are
// trimmed too, because none of their pixels is as bright as the ground.
TEST(LiftingRegionsTest, AShadowChainedToAnObjectThroughASoftEdgeIsGround) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  for (const Eigen::Vector3f& key : {Eigen::Vector3f(1, -0.5f, 1), Eigen::Vector3f(0, -1, 1), Eigen::Vector3f(1, -0.3f, 0.8f),
                                     Eigen::Vector3f(1, 0, 1), Eigen::Vector3f(1, 0, 0.6f), Eigen::Vector3f(-1, -1, 1)}) {
    RenderStyle style;
    style.key = key;
    style.shadow = 0.9f;
    style.shadow_blur = 0.01f;
    TheRenderer().SetStyle(style);
    const Frame frame = Halved(RenderView(scene, 30, 30, 640, 480));
    TheRenderer().SetStyle(RenderStyle{});
    ImageMask guessed;
    const ImageDepth lifted = DepthFromGround(frame.rgb, frame.camera, &guessed);
    const auto [called_object, ground] = CalledObject(frame, guessed, false);
    EXPECT_LT(called_object, 0.01 * ground) << "key light " << key.transpose() << ": " << called_object << " of " << ground;
    FeatureMap map;
    ASSERT_TRUE(map.Fuse(frame.rgb, lifted, frame.camera, &guessed).ok());
    const std::vector<Proposal> proposals = ProposeBoxes(map);
    ASSERT_FALSE(proposals.empty());
    EXPECT_GT(Iou3d(proposals[0].box, scene.object(0).box), 0.5) << "key light " << key.transpose();
  }
}

// The regions stage alone: each object of a generated scene is mostly one
// region, and what is guessed is what is not ground.
TEST(LiftingRegionsTest, EachObjectIsMostlyOneRegion) {
  const Scene scene = Generated(5, 17);
  const Frame frame = RenderView(scene, 40, 30);
  Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
  RunThrough(lifter, Through::kRegions);
  for (size_t i = 0; i < scene.size(); ++i) {
    if (std::count(frame.mask.pixels.begin(), frame.mask.pixels.end(), i + 1) < 200) continue;
    EXPECT_GT(HeldBy(frame, lifter, static_cast<int>(i)).first, 0.8) << scene.object(i).Description();
  }
  for (size_t i = 0; i < lifter.labels().size(); ++i)
    ASSERT_EQ(lifter.guessed().pixels[i] != 0, lifter.labels()[i] >= 0) << "pixel " << i;
  int pixels = 0;
  for (const Region& r : lifter.regions()) pixels += r.pixels;
  EXPECT_EQ(pixels, std::count_if(lifter.labels().begin(), lifter.labels().end(), [](int k) { return k >= 0; }));
}

}  // namespace
}  // namespace els
