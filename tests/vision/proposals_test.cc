#include "vision/proposals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tests/vision/render_helpers.h"

namespace els {
namespace {

// Proposals from one RGB-D view of generated scenes: most objects found
// with a 3D IoU of 0.5 or more, amodally (the boxes' backs are hidden).
TEST(ProposalsTest, FindMostObjectsOfGeneratedScenesFromOneView) {
  int objects = 0, found = 0, proposals = 0, true_positives = 0;
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const Scene scene = Generated(4, 100 + seed);
    const Frame frame = RenderView(scene, 30.0 * seed, 40);
    FeatureMap map;
    ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
    const std::vector<Proposal> boxes = ProposeBoxes(map);
    proposals += static_cast<int>(boxes.size());
    for (const Object& o : scene.objects()) {
      ++objects;
      found += BestIou(boxes, o) >= 0.5;
    }
    for (const Proposal& p : boxes) {
      bool hit = false;
      for (const Object& o : scene.objects()) hit |= Iou3d(p.box, o.box) >= 0.5;
      true_positives += hit;
    }
  }
  EXPECT_GE(found, objects * 8 / 10) << found << " of " << objects;
  EXPECT_GE(true_positives, proposals * 8 / 10) << true_positives << " of " << proposals;
}

// A turned cube and a cylinder that nearly touch (a test scene's) make one
// component of occupied voxels, as wide as a bowl's: one box took both, or a
// box would take the cube and a sliver of the cylinder. Eroded, its footprint
// parts, and each part is proposed as an object. Not asked for, as they stay
// one box: from depth at azimuths 0 and 45.
TEST(ProposalsTest, TouchingObjectsAreTwo) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kGreen, SizeClass::kLarge, Material::kMetal, -2.37, -1.42, 0.9));
  scene.Add(MakeObject(Shape::kCylinder, Color::kBrown, SizeClass::kLarge, Material::kRubber, -2.95, 0.15, 0));
  for (const auto& [azimuth, lifted] : {std::pair(90.0, false), std::pair(135.0, false), std::pair(180.0, false),
                                        std::pair(270.0, false), std::pair(0.0, true), std::pair(225.0, true)}) {
    const Frame frame = RenderView(scene, azimuth, 40);
    FeatureMap map;
    ASSERT_TRUE((lifted ? FuseFromGround(map, frame.rgb, frame.camera).status()
                        : map.Fuse(frame.rgb, frame.depth, frame.camera)).ok());
    const std::vector<Proposal> boxes = ProposeBoxes(map);
    for (size_t i = 0; i < 2; ++i)
      EXPECT_GT(BestIou(boxes, scene.object(i)), 0.5) << scene.object(i).Description() << " from azimuth " << azimuth
                                                      << (lifted ? ", lifted from colour" : ", from depth");
  }
}

// In a map of lifted views alone, the proposals are the lifted shapes, best
// fit first, one of two that overlap by a 3D IoU above 0.1 dropped; a
// measured view among them brings back the voxels' components. Forget drops
// the shapes whose centres it holds.
TEST(ProposalsTest, ALiftedMapsProposalsAreItsShapes) {
  const Scene scene = Generated(4, 101);
  const Frame frame = RenderView(scene, 30, 40);
  std::vector<Solid> solids;
  (void)DepthFromGround(frame.rgb, frame.camera, nullptr, &solids);
  ASSERT_GE(solids.size(), 3u);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  EXPECT_TRUE(map.shaped_only());
  const std::vector<Proposal> boxes = ProposeBoxes(map);
  ASSERT_FALSE(boxes.empty());
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(std::any_of(solids.begin(), solids.end(), [&](const Solid& s) { return s.box == boxes[i].box; })) << i;
    EXPECT_GT(boxes[i].voxels, 0) << i;
    if (i > 0) {
      EXPECT_LE(boxes[i].score, boxes[i - 1].score);
    }
  }
  for (const Solid& s : solids)
    EXPECT_TRUE(std::any_of(boxes.begin(), boxes.end(), [&](const Proposal& p) { return IouAbove(s.box, p.box, 0.1); }));

  map.Forget(boxes[0].box);
  EXPECT_LT(map.solids().size(), solids.size());
  EXPECT_TRUE(std::none_of(map.solids().begin(), map.solids().end(), [&](const Solid& s) { return s.box == boxes[0].box; }));
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  EXPECT_FALSE(map.shaped_only());
  const std::vector<Proposal> measured = ProposeBoxes(map);
  EXPECT_FALSE(std::any_of(measured.begin(), measured.end(), [&](const Proposal& p) {
    return std::any_of(solids.begin(), solids.end(), [&](const Solid& s) { return s.box == p.box; });
  }));
}

// A shape fitted off the map's grid (to something outside the workspace)
// is not kept, so it is not proposed.
TEST(ProposalsTest, ALiftedShapeOffTheGridIsNotKept) {
  const Scene scene = Generated(4, 101);
  const Frame frame = RenderView(scene, 30, 40);
  ImageMask guessed;
  std::vector<Solid> solids;
  const ImageDepth depth = DepthFromGround(frame.rgb, frame.camera, &guessed, &solids);
  ASSERT_FALSE(solids.empty());
  Solid off = solids[0];
  off.box.center.y() = 13.8;  // the grid ends at y = 4
  off.score = 1;              // better than any fitted shape
  solids.push_back(off);
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, depth, frame.camera, &guessed, &solids).ok());
  EXPECT_EQ(map.solids().size(), solids.size() - 1);
  for (const Proposal& p : ProposeBoxes(map)) EXPECT_FALSE(p.box == off.box);
}

// A bowl's rim in two arcs (the near one pinched where something in front
// hid it, the far one thin) is joined into one component as wide as a bowl.
// Eroded, the near arc parts in two and the far one vanishes: the parting
// would leave the far arc to no piece, so the rim stays whole, one bowl.
TEST(ProposalsTest, ARimWhoseArcsErodeUnevenlyIsOneBowl) {
  FeatureMap map;
  const MapGrid& g = map.grid();
  const double radius = 0.6, top = 0.3;  // metres: the rim's outside and height
  for (int y = 0; y < g.ny; ++y)
    for (int x = 0; x < g.nx; ++x) {
      const Eigen::Vector3d c = map.Center(x, y, 0);
      const double r = c.head<2>().norm(), degrees = std::atan2(c.y(), c.x()) * 180 / std::numbers::pi;
      const bool near = degrees > -170 && degrees < -10, far = degrees > 10 && degrees < 170;
      const bool pinched = std::abs(degrees + 90) < 10;
      const double wall = far || pinched ? 0.05 : 0.15;  // one cell, or three
      if (!(near || far) || r > radius || r < radius - wall) continue;
      for (int z = 1; (z + 0.5) * g.voxel_m < top; ++z)
        map.Paint(map.Index(x, y, z), 4, 0, {0.5f, 0.5f, 0.5f});
    }
  const std::vector<Proposal> boxes = ProposeBoxes(map);
  ASSERT_EQ(boxes.size(), 1u);
  Box bowl;
  bowl.center = {0, 0, top / 2};
  bowl.half_extents = {radius, radius, top / 2};
  EXPECT_GT(Iou3d(boxes[0].box, bowl), 0.7) << boxes[0].box.center.transpose() << " / "
                                           << boxes[0].box.half_extents.transpose();
}

}  // namespace
}  // namespace els
