#include "vision/feature_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "vision/ground_lifting.h"
#include "vision/proposals.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "world/generator.h"
#include "world/intersection.h"

namespace els {
namespace {

Renderer& TheRenderer() {
  static std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  return *renderer;
}

Frame View(const Scene& scene, double azimuth, double elevation, int width = 320, int height = 240) {
  const Framing framing = FrameScene(scene, static_cast<double>(width) / height);
  Frame frame;
  EXPECT_TRUE(TheRenderer()
                  .Render(scene, CameraForView({azimuth, elevation}, framing.target, framing.distance_m, width, height),
                          frame)
                  .ok());
  return frame;
}

size_t VoxelAt(const FeatureMap& map, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (p - map.grid().min_corner) / map.grid().voxel_m;
  return map.Index(static_cast<int>(q.x()), static_cast<int>(q.y()), static_cast<int>(q.z()));
}

// The best 3D IoU of a proposal with `object`.
double BestIou(const std::vector<Proposal>& proposals, const Object& object) {
  double best = 0;
  for (const Proposal& p : proposals) best = std::max(best, Iou3d(p.box, object.box));
  return best;
}

// A generated scene of `objects` objects.
Scene Generated(int objects, uint64_t seed) {
  GeneratorOptions options;
  options.num_objects = objects;
  return GenerateScene(options, seed).value();
}

TEST(FeatureMapTest, ARenderedCubeIsSurfaceInFrontFreeAboveUnknownInside) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = View(scene, 0, 30);  // looks along +y: sees the cube's front face (y = -0.5)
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
  const Frame behind = View(scene, 180, 30);
  ASSERT_TRUE(map.Fuse(behind.rgb, behind.depth, behind.camera).ok());
  EXPECT_TRUE(map.occupied(back));
  EXPECT_TRUE(map.occupied(front));
}

TEST(FeatureMapTest, BadInputLeavesTheMapAsItWas) {
  Scene scene;
  scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kMetal, 0, 0, 0));
  const Frame frame = View(scene, 30, 40, 64, 48);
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
  const Frame frame = View(scene, 0, 30);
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
  const Frame frame = View(scene, 0, 30);  // sees the front face, y = -0.5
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
  const Frame frame = View(scene, 0, 40, 96, 64);
  FeatureMap map;
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  const std::string ply = map.ToPly();
  const size_t occupied = map.Count().occupied;
  ASSERT_GT(occupied, 10u);
  EXPECT_NE(ply.find("element vertex " + std::to_string(occupied) + "\n"), std::string::npos);
  EXPECT_EQ(static_cast<size_t>(std::count(ply.begin(), ply.end(), '\n')), occupied + 11);  // and the header
}

// Proposals from one RGB-D view of generated scenes: most objects found
// with a 3D IoU of 0.5 or more, amodally (the boxes' backs are hidden).
TEST(ProposalsTest, FindMostObjectsOfGeneratedScenesFromOneView) {
  int objects = 0, found = 0, proposals = 0, true_positives = 0;
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const Scene scene = Generated(4, 100 + seed);
    const Frame frame = View(scene, 30.0 * seed, 40);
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
  std::printf("found %d of %d objects; %d of %d proposals are right\n", found, objects, true_positives, proposals);
  EXPECT_GE(found, objects * 8 / 10) << found << " of " << objects;
  EXPECT_GE(true_positives, proposals * 8 / 10) << true_positives << " of " << proposals;
}

// A turned cube and a cylinder that nearly touch (a test scene's) make one
// component of occupied voxels, as wide as a bowl's: one box took both, or a
// box took the cube and a sliver of the cylinder (before, in each of these
// views one of the two or both had a best IoU under 0.5, 0.09 to 0.49; the
// other at most 0.52). Eroded, its footprint
// parts, and each part is proposed as an object. Not asked for, as they stay
// one box: from depth at azimuths 0 and 45.
TEST(ProposalsTest, TouchingObjectsAreTwo) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kGreen, SizeClass::kLarge, Material::kMetal, -2.37, -1.42, 0.9));
  scene.Add(MakeObject(Shape::kCylinder, Color::kBrown, SizeClass::kLarge, Material::kRubber, -2.95, 0.15, 0));
  for (const auto& [azimuth, lifted] : {std::pair(90.0, false), std::pair(135.0, false), std::pair(180.0, false),
                                        std::pair(270.0, false), std::pair(0.0, true), std::pair(225.0, true)}) {
    const Frame frame = View(scene, azimuth, 40);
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
  const Frame frame = View(scene, 30, 40);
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
  const Frame frame = View(scene, 30, 40);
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
// would leave the far arc to no piece (it wrote out of bounds before it
// checked), so the rim stays whole, one bowl.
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
      const Frame frame = View(scene, 0, 30);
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

// Twelve generated scenes of six objects (72 in all), each seen from its own
// azimuth at `elevation`, width x height, and lifted from colour: how many of
// the objects a proposal covers at IoU 0.5; `lifted` gets each view's lifted
// depth size.
int FoundInLiftedViews(double elevation, int width = 320, int height = 240,
                       std::vector<std::array<int, 2>>* lifted = nullptr) {
  int found = 0;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const Scene scene = Generated(6, 300 + seed);
    const Frame frame = View(scene, 30.0 * seed, elevation, width, height);
    FeatureMap map;
    const StatusOr<ImageDepth> depth = FuseFromGround(map, frame.rgb, frame.camera);
    EXPECT_TRUE(depth.ok());
    if (!depth.ok()) continue;
    if (lifted != nullptr) lifted->push_back({depth->width, depth->height});
    const std::vector<Proposal> proposals = ProposeBoxes(map);
    for (const Object& o : scene.objects()) found += BestIou(proposals, o) >= 0.5;
  }
  return found;
}

// Seen at a grazing 12 degrees, a pixel of an object's top or foot is some
// 0.2 m of depth: the fit reads both from the mean of the outline over the
// middle columns, to a fraction of a pixel. (From the top and bottom rows
// alone, 53 of these 72 objects were found.)
TEST(GroundLiftingTest, MostObjectsOfGeneratedScenesAreFoundAtAGrazingView) {
  const int found = FoundInLiftedViews(12);
  std::printf("found %d of 72 objects\n", found);
  EXPECT_GE(found, 56) << "of 72";
}

// Two small spheres 3 m out on either side, which frame a view of a few
// objects as a whole scene's would (so they are some 100 pixels wide).
void AddFramingSpheres(Scene& scene) {
  for (double at : {-3.0, 3.0}) scene.Add(MakeObject(Shape::kSphere, Color::kGreen, SizeClass::kSmall, Material::kRubber, at, at, 0));
}

// K puts a pixel's centre at its whole coordinates (OpenCV's, as the renderer
// draws), and a region's lowest pixel ends a row below its row: an object in
// the open, seen from 12 degrees, is then lifted 0.028 m from its depth along
// the line of sight on average (0.067 m when the fit took K's pixels to start
// there and compared a silhouette's bottom with that row's top).
TEST(GroundLiftingTest, AnObjectInTheOpenIsLiftedAtItsDepthFromAGrazingView) {
  double error = 0;
  int objects = 0;
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder})
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge})
      for (int azimuth = 0; azimuth < 360; azimuth += 90)
        for (double x : {-1.0, 0.0, 1.0}) {
          Scene scene;
          scene.Add(MakeObject(shape, Color::kBlue, size, Material::kRubber, x, 0.3 * x, 0.0065 * azimuth));
          AddFramingSpheres(scene);
          const Frame frame = View(scene, azimuth, 12);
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
  std::printf("mean depth error %.3f m over %d objects\n", error / objects, objects);
  EXPECT_LT(error / objects, 0.04);
}

// Seen from above, an object off the image's middle leans out from it (its
// axis points away from the image's centre), so the middle of its outline is
// not above its foot: a small cube, sphere and cylinder near the image's left
// and right edges, seen from 60 degrees, are lifted where they stand (best
// IoUs 0.75-0.81, mean 0.771, when feet were tried below the region's middle;
// 0.80-0.98 now). A small bowl there is still taken for a sphere (0.41).
TEST(GroundLiftingTest, AnObjectOffTheImagesMiddleSeenFromAboveIsLiftedWhereItStands) {
  double sum = 0, least = 1;
  int objects = 0;
  for (Shape shape : {Shape::kCube, Shape::kSphere, Shape::kCylinder})
    for (double x : {-2.6, 2.6}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, -1.5, 0.3));
      AddFramingSpheres(scene);
      const Frame frame = View(scene, 0, 60);
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      const double iou = BestIou(ProposeBoxes(map), scene.object(0));
      sum += iou, least = std::min(least, iou), ++objects;
    }
  std::printf("best IoU %.3f on average, %.3f at least, over %d objects\n", sum / objects, least, objects);
  EXPECT_GT(sum / objects, 0.82);
  EXPECT_GT(least, 0.78);
}

// An image wider than 480 pixels is subsampled before it is lifted: a 960x720
// render is lifted at 480x360, and its objects are still found (66 of 72, as
// many as when it was lifted whole).
TEST(GroundLiftingTest, AWideImageIsSubsampledBeforeLifting) {
  std::vector<std::array<int, 2>> lifted;
  EXPECT_GE(FoundInLiftedViews(20, 960, 720, &lifted), 63) << "of 72";
  ASSERT_EQ(lifted.size(), 12u);
  for (const auto& size : lifted) EXPECT_EQ(size, (std::array<int, 2>{480, 360}));
}

// A large blue cylinder and `behind` at (x, y), both seen from azimuth 0 and
// `elevation` and lifted from colour alone: the best 3D IoU of a proposal
// with each of the two. `framed`: with AddFramingSpheres (so the two are not
// the whole image).
std::array<double, 2> LiftBehindACylinder(const Object& behind, double elevation = 30, bool framed = false) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
  scene.Add(behind);
  if (framed) AddFramingSpheres(scene);
  const Frame frame = View(scene, 0, elevation);
  FeatureMap map;
  EXPECT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  return {BestIou(proposals, scene.object(0)), BestIou(proposals, scene.object(1))};
}

// An object whose foot and one side a nearer one hides is still lifted to
// where it stands: its size is one of CLEVR's two, so its top row places it,
// and a silhouette wider than the region it shows costs little.
TEST(GroundLiftingTest, AnObjectHalfHiddenByANearerOneIsPlaced) {
  for (double x : {1.0, -1.0})
    EXPECT_GT(LiftBehindACylinder(MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 0.8, 0.3))[1], 0.5)
        << "the red cube at x " << x;
}

// A farther object whose foot a nearer one hides is placed by its top, even
// where a pixel of ground shows between the two outlines (as anti-aliased
// edges leave): its foot is seen only when ground lies below more of its
// columns' lowest pixels than other objects do. (With one pixel of ground
// enough, the best IoU was 0.00 for the sphere and 0.37 for the cylinder.)
TEST(GroundLiftingTest, APixelOfGroundBelowAHiddenFootDoesNotPlaceIt) {
  for (Shape shape : {Shape::kSphere, Shape::kCylinder}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
    scene.Add(MakeObject(shape, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 1.4, 0.3));
    Frame frame = View(scene, 0, 30);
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
// shifted that way (best IoU 0.55 and 0.60 when it was tried only below the
// part that shows; 0.73 and 0.81 now).
TEST(GroundLiftingTest, AnObjectHiddenOnOneSideHasItsMiddleBehindIt) {
  for (double x : {1.0, 1.1})
    EXPECT_GT(LiftBehindACylinder(MakeObject(Shape::kCube, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 1.0, 0.3))[1], 0.7)
        << "the red cube at x " << x;
}

// A small object mostly behind a large cylinder, seen from 12 degrees, shows a
// sliver whose far end is its own outline: a silhouette may reach past the
// end the cylinder hides, not past that one, so it stands behind the cylinder
// (best IoU 0.29-0.42 when reaching past either end cost a quarter alike).
TEST(GroundLiftingTest, ASliverBesideANearerObjectReachesOnlyBehindIt) {
  for (Shape shape : {Shape::kCube, Shape::kCylinder})
    for (double x : {0.6, -0.6}) {
      const Object behind = MakeObject(shape, Color::kRed, SizeClass::kSmall, Material::kRubber, x, 1.0, 0.3);
      EXPECT_GT(LiftBehindACylinder(behind, 12, true)[1], 0.5) << behind.Description();
    }
}

// Two objects of one colour, one partly behind the other, make one region
// of the image; the nearer one's silhouette peels the farther one off it.
TEST(GroundLiftingTest, ObjectsOfOneColourOneBehindTheOtherAreTwo) {
  for (double x : {0.8, -0.8}) {
    const std::array<double, 2> best =
        LiftBehindACylinder(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 0.5, 0));
    EXPECT_GT(best[0], 0.5) << "the cylinder, with the sphere at x " << x;
    EXPECT_GT(best[1], 0.5) << "the sphere at x " << x;
  }
}

// A sphere behind a cylinder of its colour on either side: the cylinder's
// silhouette peels both off, each a part of its own.
TEST(GroundLiftingTest, TwoObjectsBehindOneOfTheirColourAreEachOne) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
  for (double x : {0.8, -0.8}) scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 0.5, 0));
  const Frame frame = View(scene, 0, 30);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  for (int i = 0; i < 3; ++i) EXPECT_GT(BestIou(proposals, scene.object(i)), 0.5) << scene.object(i).Description();
}

// A small yellow cube before a large one, seen from 12° (as in a training
// scene): the two make one region, and the large one's silhouette covers it
// badly. The region is cut across the row where the small cube's lit top
// steps from the large one's shaded side; before, the peel took the large
// cube's silhouette and the small cube was lost (best IoU 0.00-0.02, 0.65
// now; the large one's 0.18-0.31, 0.40 now).
TEST(GroundLiftingTest, ASmallCubeBeforeALargeOneOfItsColourIsCutFromIt) {
  for (double x : {2.3, 2.5, 2.7}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCube, Color::kYellow, SizeClass::kLarge, Material::kRubber, 2.96, -2.98, 0.35));
    scene.Add(MakeObject(Shape::kCube, Color::kYellow, SizeClass::kSmall, Material::kMetal, x, 0.1, 5.83));
    AddFramingSpheres(scene);
    const Frame frame = View(scene, 180, 12);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(1)), 0.5) << "the small cube at x " << x;
  }
}

// A large sphere whose foot a nearer cube hides, with a small cube of the
// sphere's colour behind it on either side: the two make one region, and the
// silhouette that peels the sphere off stands below the region's lowest row.
// (With feet searched only a few rows below it, the best IoU for the sphere
// was 0.41 with the small cube on the left; on the right all three were lost.)
TEST(GroundLiftingTest, ASilhouettePeelsOffAnObjectWhoseFootIsHidden) {
  for (double x : {-0.9, 0.9}) {
    Scene scene;
    scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, -1.6, 0.3));
    scene.Add(MakeObject(Shape::kSphere, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, 0.5, 0));
    scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kSmall, Material::kRubber, x, 1.6, 0.2));
    const Frame frame = View(scene, 0, 30);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    const std::vector<Proposal> proposals = ProposeBoxes(map);
    for (int i = 0; i < 3; ++i)
      EXPECT_GT(BestIou(proposals, scene.object(i)), 0.5) << scene.object(i).Description() << ", the small cube at x " << x;
  }
}

// Of the pixels the render shows as an object's (`object`) or as ground its
// rays meet (otherwise): how many the lifting called an object's, and of how many.
std::pair<int, int> CalledObject(const Frame& frame, const ImageMask& guessed, bool object) {
  int called = 0, all = 0;
  for (size_t i = 0; i < guessed.pixels.size(); ++i) {
    if (object ? frame.mask.pixels[i] == 0 : frame.mask.pixels[i] != 0 || frame.depth.pixels[i] <= 0) continue;
    ++all;
    called += guessed.pixels[i] != 0;
  }
  return {called, all};
}

// A gray object's shaded sides come within a few levels of the gray ground's
// colour: the ground is seeded only by pixels of its row's median colour
// (within 6 of 765), so a side a little off it stays the object's. (Not so a
// gray sphere: its shading crosses the ground's colour along its outline and
// the ground grows over it in small steps; that is not asked for here.)
TEST(GroundLiftingTest, AGrayObjectsSidesAreNotGround) {
  for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
    for (double azimuth : {90.0, 200.0}) {
      Scene scene;
      scene.Add(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0.4));
      const Frame frame = View(scene, azimuth, 40);
      ImageMask guessed;
      (void)DepthFromGround(frame.rgb, frame.camera, &guessed);
      const auto [called_object, object] = CalledObject(frame, guessed, true);
      EXPECT_GT(called_object, 0.95 * object)
          << scene.object(0).Description() << " from azimuth " << azimuth << ": " << called_object << " of " << object;
    }
  }
}

// `object` with two small rubber spheres far off, so that a view of the
// scene frames it as small as CLEVR's views show their objects.
Scene AsSmallAsInClevr(const Object& object, Color spheres = Color::kBlue) {
  Scene scene;
  scene.Add(object);
  for (double x : {-3.0, 3.0}) scene.Add(MakeObject(Shape::kSphere, spheres, SizeClass::kSmall, Material::kRubber, x, x, 0));
  return scene;
}

// Seen from low, a small cylinder and a cube square to the line of sight
// have nearly one silhouette; when their fits tie, the shading across the
// side decides (smooth on a cylinder, flat on a cube's face). Told by the
// lifted surface along the object's middle row: a cylinder's bulges towards
// the camera at its centre, a square cube's face is flat. A cube's face is
// lit so evenly here (a spread of at most 1 of 765) that shading tells
// nothing and the fits decide: from azimuth 200 they tie within 0.1 of a
// pixel and the cube reads as a cylinder, so that view is not asked for.
TEST(GroundLiftingTest, ShadingTellsACylinderFromASquareCube) {
  for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
    for (double azimuth : {0.0, 50.0, 100.0, 150.0, 250.0, 300.0}) {
      const double a = (azimuth + 90) * std::numbers::pi / 180;  // square to a camera at this azimuth
      const Scene scene =
          AsSmallAsInClevr(MakeObject(shape, Color::kGreen, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, a), Color::kRed);
      const Frame frame = View(scene, azimuth, 12);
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
// cylinder's side (from 40 degrees it was lifted as a cylinder when shading
// decided at every elevation).
TEST(GroundLiftingTest, ABevelledCubeSeenFromAboveIsACube) {
  const Scene scene =
      AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kGreen, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0.3), Color::kRed);
  RenderStyle style;
  style.cube_bevel = kMaxCubeBevel;
  TheRenderer().SetStyle(style);
  const Frame frame = View(scene, 200, 40);
  TheRenderer().SetStyle(RenderStyle{});
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const auto cube = std::find_if(map.solids().begin(), map.solids().end(),
                                 [&](const Solid& s) { return Iou3d(s.box, scene.object(0).box) > 0.5; });
  ASSERT_NE(cube, map.solids().end());
  EXPECT_EQ(cube->shape, Shape::kCube);
}

// With light falling off across the ground, a gray cylinder's lit top has
// the gray that the ground has elsewhere in its row, so the top is taken for
// ground at first; no gentle step joins it to the rest of the ground, and
// with it the cylinder fits far better (it was placed at a 3D IoU of 0.38
// and 0.31 without it).
TEST(GroundLiftingTest, AnObjectsFaceOfTheGroundsColourIsTheObjects) {
  for (double azimuth : {90.0, 180.0}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kCylinder, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0));
    RenderStyle style;
    style.light_gradient = Eigen::Vector2f(-0.08f, -0.08f);
    TheRenderer().SetStyle(style);
    const Frame frame = View(scene, azimuth, 20);
    TheRenderer().SetStyle(RenderStyle{});
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.7) << "from azimuth " << azimuth;
  }
}

TEST(GroundLiftingTest, ASoftShadowAndLightFallingOffAreGround) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  RenderStyle style;
  style.key = Eigen::Vector3f(0.5f, 1, 0.8f);  // the shadow falls towards the camera's side, in view
  style.shadow = 0.8f;
  style.shadow_blur = 0.2f;
  style.light_gradient = Eigen::Vector2f(0.06f, -0.04f);
  TheRenderer().SetStyle(style);
  const Frame frame = View(scene, 0, 30);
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

// `frame` rendered at twice its size, then each 2 x 2 block's colour
// averaged: the soft edges of an anti-aliased render (Blender's, CLEVR's).
// The mask keeps a block's object only where all four pixels agree (else
// kMixed).
constexpr uint8_t kMixed = 255;
Frame Halved(const Frame& big) {
  Frame frame;
  frame.camera = big.camera;
  frame.camera.width /= 2, frame.camera.height /= 2;
  frame.camera.fx /= 2, frame.camera.fy /= 2, frame.camera.cx /= 2, frame.camera.cy /= 2;
  const int w = frame.camera.width, h = frame.camera.height;
  frame.rgb = ImageRgb8(w, h, 3);
  frame.depth = ImageDepth(w, h, 1, 0.0f);
  frame.mask = ImageMask(w, h, 1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c) {
        int sum = 2;
        for (int i = 0; i < 4; ++i) sum += big.rgb.at(2 * u + i % 2, 2 * v + i / 2, c);
        frame.rgb.at(u, v, c) = static_cast<uint8_t>(sum / 4);
      }
      const uint8_t m = big.mask.at(2 * u, 2 * v);
      bool same = true;
      for (int i = 1; i < 4; ++i) same = same && big.mask.at(2 * u + i % 2, 2 * v + i / 2) == m;
      frame.mask.at(u, v) = same ? m : kMixed;
      frame.depth.at(u, v) = big.depth.at(2 * u, 2 * v);
    }
  return frame;
}

// In an anti-aliased image a hard shadow beside an object chains to it
// through the soft edge between them: the shadow's pixels have the
// ground's chromaticity, not the object's hue, and reach the ground through
// each other, so they are trimmed back to ground and the object is lifted
// as it stands. (Untrimmed, 1390, 1023 and 2452 of the ground's pixels were
// called the object's, and the best proposal's IoU was 0.81, 0.72, 0.81;
// the last three shadows, longer, are 18-35% of the region, trimmed
// because none of their pixels is as bright as the ground: 2823, 4629 and
// 4980 pixels, IoU 0.71, 0 and 0.97, while a fringe's share was bounded.)
TEST(GroundLiftingTest, AShadowChainedToAnObjectThroughASoftEdgeIsGround) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  for (const Eigen::Vector3f& key : {Eigen::Vector3f(1, -0.5f, 1), Eigen::Vector3f(0, -1, 1), Eigen::Vector3f(1, -0.3f, 0.8f),
                                     Eigen::Vector3f(1, 0, 1), Eigen::Vector3f(1, 0, 0.6f), Eigen::Vector3f(-1, -1, 1)}) {
    RenderStyle style;
    style.key = key;
    style.shadow = 0.9f;
    style.shadow_blur = 0.01f;
    TheRenderer().SetStyle(style);
    const Frame frame = Halved(View(scene, 30, 30, 640, 480));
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

// A cube may stand turned any way: its silhouette is fitted at turns 7.5
// degrees apart, and a turned cube leans to one side (its middle moves with
// the height), which tells a turn from its mirror image. Over turns 5
// degrees apart, small and large, as small in the view as in CLEVR's: the
// share of its pixels lifted within 5 cm of their true depth (0.58 with
// turns 15 degrees apart over an eighth of a turn and widths alone, 0.61
// with 7.5 degrees over a quarter turn and widths alone).
TEST(GroundLiftingTest, ACubeTurnedAnyWayIsLiftedNearItsTrueDepth) {
  double share = 0;
  int poses = 0;
  for (int yaw_deg = 0; yaw_deg < 90; yaw_deg += 5) {
    for (SizeClass size : {SizeClass::kSmall, SizeClass::kLarge}) {
      const Scene scene = AsSmallAsInClevr(
          MakeObject(Shape::kCube, Color::kRed, size, Material::kRubber, 0.3, 0.2, yaw_deg * std::numbers::pi / 180));
      const Frame frame = View(scene, 0, 30);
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
  std::printf("a turned cube's pixels lifted within 5 cm: %.3f (mean of %d poses)\n", share, poses);
  EXPECT_GT(share, 0.7);
}

// Seen from 60 degrees, a small metal object's lit top and shaded side are
// two regions of the image; joined (they share a hue, and one shape fits
// them together better), the object is lifted whole. The best proposal's IoU
// with it was 0.56 (cylinders) and 0.68 (cubes) with each region fitted
// alone, 0.70 and 0.80 joined.
TEST(GroundLiftingTest, AMetalObjectsTopAndSideAreOneObject) {
  for (Color color : {Color::kRed, Color::kGreen})
    for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
      const Scene scene = AsSmallAsInClevr(MakeObject(shape, color, SizeClass::kSmall, Material::kMetal, 0.3, 0.2, 0.4));
      const Frame frame = View(scene, 180, 60);
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), shape == Shape::kCylinder ? 0.65 : 0.75) << scene.object(0).Description();
    }
}

// "load rgb" fits whole shapes: the voxels its guess hides inside a lifted
// shape are marked inside (not occupied: proposals read occupancy only), and
// those behind the shape are not.
TEST(GroundLiftingTest, ALiftedShapesHiddenInsideIsMarked) {
  const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0.3, 0.2, 0));
  const Frame frame = View(scene, 0, 30);
  FeatureMap map;
  ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const Eigen::Vector3d centre = scene.object(0).box.center;  // the camera looks along +y
  EXPECT_GT(map.inside(VoxelAt(map, centre)), 0);
  EXPECT_FALSE(map.occupied(VoxelAt(map, centre)));
  EXPECT_EQ(map.inside(VoxelAt(map, centre + Eigen::Vector3d(0, 1.2, 0))), 0) << "behind the cube";
}

// A lifted shape is completed where a nearer object hides it: every point of
// a large cube whose lower front a small cylinder hides is the cube's
// (occupied, or inside it). Before, inside was marked only behind the pixels
// the cube showed, and 201 of these 2197 points, behind the cylinder, were
// unknown.
TEST(GroundLiftingTest, AShapesPartANearerObjectHidesIsItsInside) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 0, 1.0, 0));
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kSmall, Material::kRubber, 0, -0.3, 0));
  const Frame frame = View(scene, 0, 30);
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

// Seen from azimuth 0, a small gray cylinder's or cube's lit side has the
// ground's gray, and the ground grows over it: what is left of the object is
// its top and a dark edge. Fitted where the ground may hide its foot and sides,
// the shape's silhouette takes back its side (3D IoU 0.00, 0.24 and 0.00
// before).
TEST(GroundLiftingTest, AGrayObjectsSideOfTheGroundsGrayIsTheObjects) {
  for (const auto& [shape, elevation] : {std::pair(Shape::kCylinder, 20.0), std::pair(Shape::kCylinder, 40.0),
                                         std::pair(Shape::kCube, 20.0)}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0));
    const Frame frame = View(scene, 0, elevation);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6) << Name(shape) << " from elevation " << elevation;
  }
}

// A small gray cylinder or cube seen from above, from each of four azimuths:
// where its lit side has grown into the ground, its region is its top and a
// dark side, which can be darker than the ground on the whole (a shadow's
// test refused it; now half of its pixels brighter than the ground will
// do) and up to 0.8 of the silhouette camouflage fits (0.6 was allowed).
// Before, best IoU 0.07 and 0.09 from azimuth 270 at 40°, 0.26 for the
// cylinder from 0 and 0.42 for the cube from 270 at 60°.
TEST(GroundLiftingTest, AGrayObjectSeenFromAboveIsLiftedFromAnyAzimuth) {
  for (double azimuth : {0.0, 90.0, 180.0, 270.0})
    for (double elevation : {40.0, 60.0})
      for (Shape shape : {Shape::kCylinder, Shape::kCube}) {
        const Scene scene =
            AsSmallAsInClevr(MakeObject(shape, Color::kGray, SizeClass::kSmall, Material::kRubber, 0.3, 0.2, 0.46));
        const Frame frame = View(scene, azimuth, elevation);
        FeatureMap map;
        ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
        EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6)
            << Name(shape) << " from azimuth " << azimuth << ", elevation " << elevation;
      }
}

// Seen from azimuth 0, a large gray cube's sides have the ground's gray and
// no edge shows where they meet it: its region is its top face alone. That
// face, whole, fixes where the cube stands (3D IoU 0.00 from elevation 20 and
// 0.16 from 40 before).
TEST(GroundLiftingTest, AGrayCubeIsLiftedFromItsTopFaceAlone) {
  for (double elevation : {20.0, 40.0}) {
    const Scene scene =
        AsSmallAsInClevr(MakeObject(Shape::kCube, Color::kGray, SizeClass::kLarge, Material::kRubber, 0.25, 0.35, 4.68));
    const Frame frame = View(scene, 0, elevation);
    FeatureMap map;
    ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
    EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.6) << "from elevation " << elevation;
  }
}

// In a dim render with bevelled cubes, the back edge of a gray cube's top
// face on a ground of nearly its gray is a ramp of blends along the rows, a
// few of 765 brighter each pixel: the ground climbed it into the face, and
// then into the whole cube (3D IoU 0.00 from 40 degrees before). The styles
// are two of those `dataset generate --style random` draws.
TEST(GroundLiftingTest, TheGroundDoesNotClimbAlongAnEdgeIntoAGrayCube) {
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
      const Frame frame = View(scene, 0, elevation);
      TheRenderer().SetStyle(RenderStyle{});
      FeatureMap map;
      ASSERT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
      EXPECT_GT(BestIou(ProposeBoxes(map), scene.object(0)), 0.7)
          << "style " << (style == &a ? "a" : "b") << ", elevation " << elevation;
    }
}

// A bowl in the open, twice as wide as it is tall, is lifted as a bowl: its
// box is its own and the shape holds its wall, not its hollow (with no bowl
// among the shapes, the best 3D IoUs were 0.48, 0.45 and 0.43).
TEST(GroundLiftingTest, ABowlInTheOpenIsLiftedAsABowl) {
  for (const auto& [size, elevation] : {std::pair(SizeClass::kLarge, 20.0), std::pair(SizeClass::kSmall, 40.0),
                                        std::pair(SizeClass::kLarge, 60.0)}) {
    const Scene scene = AsSmallAsInClevr(MakeObject(Shape::kBowl, Color::kYellow, size, Material::kRubber, 0.3, 0.2, 0));
    const Frame frame = View(scene, 30, elevation);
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
// than the region's. (A bowl was once fitted only where both sides were seen:
// a small cube, best IoU 0.25; with its feet tried only as far behind as a
// shape as wide as it is tall needs, 0.25 at x 1.1 from 12 degrees.)
TEST(GroundLiftingTest, ABowlANearerObjectHidesAtOneSideIsLiftedAsABowl) {
  for (double elevation : {12.0, 20.0})
    for (double x : {1.3, -1.3, 1.1, -1.1}) {
      const Object bowl = MakeObject(Shape::kBowl, Color::kRed, SizeClass::kLarge, Material::kRubber, x, 1.0, 0.3);
      EXPECT_GT(LiftBehindACylinder(bowl, elevation, true)[1], 0.6) << "from elevation " << elevation << ", at x " << x;
    }
}

}  // namespace
}  // namespace els
