#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// Lifting colour alone by the ground plane: the ground's depth is exact, a
// lone object's pixels are told from the ground and put near their true
// depth (a cube, fitted at turns 7.5 degrees apart, less closely), and the
// lifted map proposes the object where it stands.
TEST(GroundLiftingTest, ALoneObjectIsLiftedNearItsTrueDepth) {
  for (Shape shape : {Shape::kSphere, Shape::kCylinder, Shape::kCube}) {
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kRed, size, Material::kRubber, 0.3, 0.2, 0.4));
      const Frame frame = RenderView(scene, 0, 30);
      const ImageDepth lifted = DepthFromGround(frame.rgb, frame.camera);
      int ground = 0, ground_exact = 0, object = 0, object_near = 0;
      for (int v = 0; v < frame.rgb.height; ++v)
        for (int u = 0; u < frame.rgb.width; ++u) {
          const float truth = frame.depth.at(u, v), got = lifted.at(u, v);
          if (truth <= 0) continue;
          if (frame.mask.at(u, v) == 0) {
            ++ground;
            ground_exact += std::abs(got - truth) < 0.01 * truth;
          } else {
            ++object;
            object_near += got > 0 && std::abs(got - truth) < 0.1 + 0.1 * scene.object(0).box.half_extents.x();
          }
        }
      const std::string what = scene.object(0).Description();
      EXPECT_GT(ground_exact, 0.98 * ground) << what;
      EXPECT_GT(object_near, (shape == Shape::kCube ? 0.5 : 0.85) * object) << what << ": " << object_near << " of " << object;
      FeatureMap map;
      ASSERT_TRUE(map.Fuse(frame.rgb, lifted, frame.camera).ok());
      const std::vector<Proposal> proposals = ProposeBoxes(map);
      ASSERT_FALSE(proposals.empty()) << what;
      EXPECT_GT(Iou3d(proposals[0].box, scene.object(0).box), 0.5) << what << ": " << proposals[0].box.center.transpose();
    }
  }
}

// Seen at a grazing 12 degrees, a pixel of an object's top or foot is some
// 0.2 m of depth: the fit reads both from the mean of the outline over the
// middle columns, to a fraction of a pixel.
TEST(GroundLiftingTest, MostObjectsOfGeneratedScenesAreFoundAtAGrazingView) {
  const int found = FoundInLiftedViews(12);
  EXPECT_GE(found, 56) << "of 72";
}

// An image wider than 480 pixels is subsampled before it is lifted: a 960x720
// render is lifted at 480x360, and its objects are still found.
TEST(GroundLiftingTest, AWideImageIsSubsampledBeforeLifting) {
  std::vector<std::array<int, 2>> lifted;
  EXPECT_GE(FoundInLiftedViews(20, 960, 720, &lifted), 63) << "of 72";
  ASSERT_EQ(lifted.size(), 12u);
  for (const auto& size : lifted) EXPECT_EQ(size, (std::array<int, 2>{480, 360}));
}

}  // namespace
}  // namespace els
