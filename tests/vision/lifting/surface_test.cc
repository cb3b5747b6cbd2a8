#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// "load rgb" fits whole shapes: the voxels its guess hides inside a lifted
// shape are marked inside (not occupied: proposals read occupancy only), and
// those behind the shape are not.
TEST(LiftingSurfaceTest, ALiftedShapesHiddenInsideIsMarked) {
  const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = RenderView(scene, 0, 30);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const Eigen::Vector3d centre = scene.object(0).box.center;  // the camera looks along +y
  EXPECT_GT(map.inside(VoxelAt(map, centre)), 0);
  EXPECT_FALSE(map.occupied(VoxelAt(map, centre)));
  EXPECT_EQ(map.inside(VoxelAt(map, centre + Eigen::Vector3d(0, 1.2, 0))), 0) << "behind the cube";
}

// A lifted shape is completed where a nearer object hides it: every point of
// a large cube whose lower front a small cylinder hides is the cube's
// (occupied, or inside it), behind the cylinder too.
TEST(LiftingSurfaceTest, AShapesPartANearerObjectHidesIsItsInside) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 1.0, 0));
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kSmall, Material::kRubber, 0, -0.3, 0));
  const Frame frame = RenderView(scene, 0, 30);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const Box& cube = scene.object(0).box;
  int held = 0, all = 0;
  for (double x = -0.6; x <= 0.6; x += 0.1)
    for (double y = -0.6; y <= 0.6; y += 0.1)
      for (double z = -0.6; z <= 0.6; z += 0.1, ++all) {
        const size_t i = VoxelAt(map, cube.center + Eigen::Vector3d(x, y, z));
        held += map.occupied(i) || map.inside(i) > map.free(i);
      }
  EXPECT_EQ(held, all);
}

// The surface stage alone: one solid per fitted region, and every pixel of
// a region gets a depth only on its shape, near the render's.
TEST(LiftingSurfaceTest, EachFittedRegionIsASolidAndItsPixelsLieOnIt) {
  const Scene scene = Generated(4, 23);
  const Frame frame = RenderView(scene, 20, 30);
  Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
  RunThrough(lifter, Through::kJoins);
  std::vector<Solid> solids;
  lifter.FillDepth(&solids);
  const size_t fitted = static_cast<size_t>(std::count_if(lifter.fits().begin(), lifter.fits().end(),
                                                          [](const ShapeFit& f) { return std::isfinite(f.miss); }));
  EXPECT_EQ(solids.size(), fitted);
  for (const Solid& s : solids) {
    EXPECT_GT(s.score, 0);
    EXPECT_LT(s.score, 1);
    EXPECT_NEAR(s.box.center.z(), s.box.half_extents.z(), 1e-9);  // standing on the ground
  }
  int near = 0, lifted = 0;
  for (size_t i = 0; i < frame.mask.pixels.size(); ++i) {
    if (lifter.labels()[i] < 0 || frame.mask.pixels[i] == 0 || lifter.depth().pixels[i] <= 0) continue;
    ++lifted;
    near += std::abs(lifter.depth().pixels[i] - frame.depth.pixels[i]) < 0.3;
  }
  EXPECT_GT(lifted, 0);
  EXPECT_GT(near, 0.8 * lifted) << near << " of " << lifted;
}

}  // namespace
}  // namespace els
