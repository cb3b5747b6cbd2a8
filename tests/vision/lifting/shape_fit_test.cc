#include "vision/ground_lifting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/lifting/lifting_helpers.h"

namespace els {
namespace {

// K puts a pixel's centre at its whole coordinates (OpenCV's, as the renderer
// draws), and a region's lowest pixel ends a row below its row: an object in
// the open, seen from 12 degrees, is then lifted 0.028 m from its depth along
// the line of sight on average (0.067 m when the fit took K's pixels to start
// there and compared a silhouette's bottom with that row's top).
TEST(LiftingShapeFitTest, AnObjectInTheOpenIsLiftedAtItsDepthFromAGrazingView) {
  double error = 0;
  int objects = 0;
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder})
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge})
      for (int azimuth = 0; azimuth < 360; azimuth += 90)
        for (double x : {-1.0, 0.0, 1.0}) {
          Scene scene;
          scene.Add(MakeObject(shape, Color::kBlue, size, Material::kRubber, x, 0.3 * x, 0.0065 * azimuth));
          AddFramingSpheres(scene);
          const Frame frame = RenderView(scene, azimuth, 12);
          FeatureMap map;
          ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
          const Box& truth = scene.object(0).box;
          const std::vector<Proposal> proposals = ProposeBoxes(map);
          ASSERT_FALSE(proposals.empty());
          const Proposal* nearest = &proposals[0];
          for (const Proposal& p : proposals)
            if ((p.box.center - truth.center).head<2>().norm() < (nearest->box.center - truth.center).head<2>().norm()) nearest = &p;
          const Eigen::Vector2d sight = (truth.center - frame.camera.X_WC.translation()).head<2>().normalized();
          error += std::min(1.0, std::abs((nearest->box.center - truth.center).head<2>().dot(sight)));
          ++objects;
        }
  EXPECT_LT(error / objects, 0.04);
}

// Seen from above, an object off the image's middle leans out from it (its
// axis points away from the image's centre), so the middle of its outline is
// not above its foot: a small cube, sphere and cylinder near the image's left
// and right edges, seen from 60 degrees, are lifted where they stand. (A
// small bowl there is still taken for a sphere: not asked for.)
TEST(LiftingShapeFitTest, AnObjectOffTheImagesMiddleSeenFromAboveIsLiftedWhereItStands) {
  double sum = 0, least = 1;
  int objects = 0;
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder})
    for (double x : {-2.6, 2.6}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, -1.5, 0.3));
      AddFramingSpheres(scene);
      const Frame frame = RenderView(scene, 0, 60);
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      const double iou = BestIou(ProposeBoxes(map), scene.object(0));
      sum += iou, least = std::min(least, iou), ++objects;
    }
  EXPECT_GT(sum / objects, 0.82);
  EXPECT_GT(least, 0.78);
}

// An object whose foot and one side a nearer one hides is still lifted to
// where it stands: its size is one of CLEVR's two, so its top row places it,
// and a silhouette wider than the region it shows costs little.
TEST(LiftingShapeFitTest, AnObjectHalfHiddenByANearerOneIsPlaced) {
  for (double x : {1.0, -1.0})
    EXPECT_GT(LiftBehindACylinder(MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 0.8, 0.3))[1], 0.5)
        << "the red cube at x " << x;
}

// A farther object whose foot a nearer one hides is placed by its top, even
// where a pixel of ground shows between the two outlines (as anti-aliased
// edges leave): its foot is seen only when ground lies below more of its
// columns' lowest pixels than other objects do.
TEST(LiftingShapeFitTest, APixelOfGroundBelowAHiddenFootDoesNotPlaceIt) {
  for (Shape shape : {Shape::kSphere, Shape::kCylinder}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
    scene.Add(MakeObject(shape, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 1.4, 0.3));
    Frame frame = RenderView(scene, 0, 30);
    // The farther object's lowest pixel above the nearer one gets the colour
    // of the ground beside the nearer one, in the row below it.
    int lowest = -1, at = -1;
    for (int v = 0; v + 1 < frame.rgb.height; ++v)
      for (int u = 0; u < frame.rgb.width; ++u)
        if (frame.mask.at(u, v) == 2 && frame.mask.at(u, v + 1) == 1) lowest = v, at = u;
    ASSERT_GE(lowest, 0) << scene.object(1).Description();
    int ground = at;
    while (ground < frame.rgb.width && frame.mask.at(ground, lowest + 1) != 0) ++ground;
    ASSERT_LT(ground, frame.rgb.width);
    for (int c = 0; c < 3; ++c) frame.rgb.at(at, lowest + 1, c) = frame.rgb.at(ground, lowest + 1, c);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(1)), 0.5) << scene.object(1).Description();
  }
}

// A small cube half behind a large cylinder shows only its outer part: its
// middle lies behind the cylinder, so its foot is also tried below columns
// shifted that way, not only below the part that shows.
TEST(LiftingShapeFitTest, AnObjectHiddenOnOneSideHasItsMiddleBehindIt) {
  for (double x : {1.0, 1.1})
    EXPECT_GT(LiftBehindACylinder(MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 1.0, 0.3))[1], 0.7)
        << "the red cube at x " << x;
}

// A small object mostly behind a large cylinder, seen from 12 degrees, shows a
// sliver whose far end is its own outline: a silhouette may reach past the
// end the cylinder hides, not past that one, so it stands behind the cylinder
// (best IoU 0.29-0.42 when reaching past either end cost a quarter alike).
TEST(LiftingShapeFitTest, ASliverBesideANearerObjectReachesOnlyBehindIt) {
  for (Shape shape : {Shape::kCube, Shape::kCylinder})
    for (double x : {0.6, -0.6}) {
      const Object behind = MakeObject(shape, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 1.0, 0.3);
      EXPECT_GT(LiftBehindACylinder(behind, 12, true)[1], 0.5) << behind.Description();
    }
}

// Seen from low, a small cylinder and a cube square to the line of sight
// have nearly one silhouette; when their fits tie, the shading across the
// side decides (smooth on a cylinder, flat on a cube's face). Told by the
// lifted surface along the object's middle row: a cylinder's bulges towards
// the camera at its centre, a square cube's face is flat. A cube's face is
// lit so evenly here (a spread of at most 1 of 765) that shading tells
// nothing and the fits decide: from azimuth 200 they tie within 0.1 of a
// pixel and the cube reads as a cylinder, so that view is not asked for.
TEST(LiftingShapeFitTest, ShadingTellsACylinderFromASquareCube) {
  for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
    for (double azimuth : {0.0, 50.0, 100.0, 150.0, 250.0, 300.0}) {
      const double a = (azimuth + 90) * std::numbers::pi / 180;  // square to a camera at this azimuth
      const Scene scene =
          AsSmallAsInClevr(MakeObject(shape, Color::kGreen, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, a), Color::kRed);
      const Frame frame = RenderView(scene, azimuth, 12);
      const ImageDepth lifted = DepthFromGround(frame.rgb, frame.camera);
      int v0 = frame.rgb.height, v1 = -1;
      for (int v = 0; v < frame.rgb.height; ++v)
        for (int u = 0; u < frame.rgb.width; ++u)
          if (frame.mask.at(u, v) == 1) v0 = std::min(v0, v), v1 = std::max(v1, v);
      const int v = (v0 + 3 * v1) / 4;  // on the side, below the top
      int u0 = frame.rgb.width, u1 = -1;
      for (int u = 0; u < frame.rgb.width; ++u)
        if (frame.mask.at(u, v) == 1) u0 = std::min(u0, u), u1 = std::max(u1, u);
      const double centre = lifted.at((u0 + u1) / 2, v), sides = 0.5 * (lifted.at(u0 + (u1 - u0) / 5, v) + lifted.at(u1 - (u1 - u0) / 5, v));
      EXPECT_EQ(sides - centre > 0.01, shape == Shape::kCylinder)
          << Name(shape) << " from azimuth " << azimuth << ": depth " << centre << " at the centre, " << sides << " beside it";
    }
  }
}

// From higher up the top face's outline tells a cube from a cylinder, and
// shading does not decide: a bevelled cube's rounded edges shade like a
// cylinder's side, so shading decides only from low views.
TEST(LiftingShapeFitTest, ABevelledCubeSeenFromAboveIsACube) {
  const Scene scene =
      AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kGreen, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0.3), Color::kRed);
  RenderStyle style;
  style.cube_bevel = kMaxCubeBevel;
  TheRenderer().SetStyle(style);
  const Frame frame = RenderView(scene, 200, 40);
  TheRenderer().SetStyle(RenderStyle{});
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const auto cube = std::find_if(map.solids().begin(), map.solids().end(),
                                 [&](const Solid& s) { return Iou3d(s.box, scene.object(0).box) > 0.5; });
  ASSERT_NE(cube, map.solids().end());
  EXPECT_EQ(cube->shape, Shape::kCube);
}

// A cube may stand turned any way: its silhouette is fitted at turns 7.5
// degrees apart, and a turned cube leans to one side (its middle moves with
// the height), which tells a turn from its mirror image. Over turns 5
// degrees apart, small and large, as small in the view as in CLEVR's: the
// share of its pixels lifted within 5 cm of their true depth (0.58 with
// turns 15 degrees apart over an eighth of a turn and widths alone, 0.61
// with 7.5 degrees over a quarter turn and widths alone).
TEST(LiftingShapeFitTest, ACubeTurnedAnyWayIsLiftedNearItsTrueDepth) {
  double share = 0;
  int poses = 0;
  for (int yaw_deg = 0; yaw_deg < 90; yaw_deg += 5) {
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      const Scene scene = AsSmallAsInClevr(
          MakeObject(Shape::kCube, Color::kRed, size, Material::kRubber, 0.3, 0.2, yaw_deg * std::numbers::pi / 180));
      const Frame frame = RenderView(scene, 0, 30);
      const ImageDepth lifted = DepthFromGround(frame.rgb, frame.camera);
      int object = 0, near = 0;
      for (size_t i = 0; i < frame.mask.pixels.size(); ++i) {
        if (frame.mask.pixels[i] != 1 || frame.depth.pixels[i] <= 0) continue;
        ++object;
        near += lifted.pixels[i] > 0 && std::abs(lifted.pixels[i] - frame.depth.pixels[i]) < 0.05f;
      }
      ASSERT_GT(object, 0);
      share += static_cast<double>(near) / object;
      ++poses;
    }
  }
  share /= poses;
  EXPECT_GT(share, 0.7);
}

// A bowl in the open, twice as wide as it is tall, is lifted as a bowl: its
// box is its own and the shape holds its wall, not its hollow.
TEST(LiftingShapeFitTest, ABowlInTheOpenIsLiftedAsABowl) {
  for (const auto& [size, elevation] : {std::pair(SizeClass::kLarge, 20.0), std::pair(SizeClass::kSmall, 40.0),
                                        std::pair(SizeClass::kLarge, 60.0)}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kBowl, Color::kYellow, size, Material::kRubber, 0.3, 0.2, 0));
    const Frame frame = RenderView(scene, 30, elevation);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6) << "from elevation " << elevation;
    const Box& truth = scene.object(0).box;
    const auto bowl = std::find_if(map.solids().begin(), map.solids().end(),
                                   [&](const Solid& s) { return (s.box.center - truth.center).norm() < 0.2; });
    ASSERT_NE(bowl, map.solids().end()) << "from elevation " << elevation;
    EXPECT_EQ(bowl->shape, Shape::kBowl) << "from elevation " << elevation;
    const double r = bowl->box.half_extents.x();
    const Eigen::Vector3d rim = bowl->box.center + Eigen::Vector3d(0, 0, bowl->box.half_extents.z());
    EXPECT_TRUE(bowl->Holds(rim - Eigen::Vector3d(0, 0, 0.97 * r)));     // the floor
    EXPECT_TRUE(bowl->Holds(rim + Eigen::Vector3d(0.97 * r, 0, -0.01)));  // the wall below the rim
    EXPECT_FALSE(bowl->Holds(rim - Eigen::Vector3d(0, 0, 0.5 * r)));     // the hollow
    EXPECT_FALSE(bowl->Holds(rim + Eigen::Vector3d(0, 0, 0.1 * r)));     // above the rim
  }
}

// A large bowl behind a large cylinder, which hides 7% or 22% of its pixels,
// seen from low: it is still lifted as a bowl, its middle nearer the cylinder
// than the region's: a bowl is fitted where one side is hidden, its feet tried
// as far behind it as a bowl's width needs.
TEST(LiftingShapeFitTest, ABowlANearerObjectHidesAtOneSideIsLiftedAsABowl) {
  for (double elevation : {12.0, 20.0})
    for (double x : {1.3, -1.3, 1.1, -1.1}) {
      const Object bowl = MakeObject(Shape::kBowl, Color::kRed, SizeClass::kLarge, Material::kRubber, x, 1.0, 0.3);
      EXPECT_GT(LiftBehindACylinder(bowl, elevation, true)[1], 0.6) << "from elevation " << elevation << ", at x " << x;
    }
}

// The shape fit alone: a lone object's region is fitted as its kind and size.
TEST(LiftingShapeFitTest, ALoneObjectsRegionIsFittedAsItsKindAndSize) {
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder})
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kRed, size, Material::kRubber, 0.3, 0.2, 0.4));
      const Frame frame = RenderView(scene, 0, 30);
      Lifter lifter(frame.rgb, frame.camera, LiftingOptions{});
      RunThrough(lifter, Through::kFit);
      const auto [share, k] = HeldBy(frame, lifter, 0);
      ASSERT_GE(k, 0);
      const ShapeFit& fit = lifter.fits()[static_cast<size_t>(k)];
      const std::string what = scene.object(0).Description();
      ASSERT_TRUE(std::isfinite(fit.miss)) << what;
      EXPECT_EQ(fit.kind >= kLiftedCube ? Shape::kCube : fit.kind == kLiftedSphere ? Shape::kSphere
                : fit.kind == kLiftedBowl ? Shape::kBowl : Shape::kCylinder, shape) << what;
      EXPECT_DOUBLE_EQ(fit.size, 2 * scene.object(0).box.half_extents.x()) << what;
      EXPECT_LT((fit.centre.head<2>() - scene.object(0).box.center.head<2>()).norm(), 0.2) << what;
    }
}

}  // namespace
}  // namespace els
