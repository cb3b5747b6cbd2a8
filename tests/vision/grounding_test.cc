#include "vision/grounding.h"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "lang/base/file.h"
#include "lang/parser.h"
#include "tests/vision/what_helpers.h"
#include "tests/world/test_models.h"
#include "world/generator.h"
#include "world/relations.h"

namespace els {
namespace {

Scene TwoCubesAndASphere() {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -1.5, 0, 0.3));
  scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kLarge, Material::kRubber, 1.5, 0, 0.2));
  scene.Add(MakeObject(Shape::kSphere, Color::kYellow, SizeClass::kSmall, Material::kRubber, 0, 2, 0));
  return scene;
}

TEST(GroundingTest, RelationsPickTheReferentAndTwinsAreAmbiguous) {
  const Scene scene = TwoCubesAndASphere();
  FeatureMap map;
  FuseRendered(scene, {0, 40}, map);
  std::vector<Box> boxes;
  for (const Object& o : scene.objects()) boxes.push_back(o.box);
  auto ground = [&](const char* text) {
    return Ground(ParseUtterance(text).value(), boxes, map, TestWhatModel(), TestWhereModel(), {}).value();
  };
  const Grounding left = ground("the cube left of the blue cube");
  ASSERT_FALSE(left.ranked.empty());
  EXPECT_FALSE(left.ambiguous);
  EXPECT_EQ(left.ranked[0].boxes[left.referent], 0);
  auto first = [&](const char* text) {  // the best assignment's box for the first noun phrase; -1 if none
    const Grounding g = ground(text);
    EXPECT_FALSE(g.ranked.empty()) << text;
    return g.ranked.empty() ? -1 : g.ranked[0].boxes[0];
  };
  EXPECT_EQ(first("the red cube"), 0);
  EXPECT_EQ(first("the cube right of the sphere"), 1);
  EXPECT_TRUE(ground("the cube").ambiguous);
  EXPECT_TRUE(ground("the green cylinder").ranked.empty());
  EXPECT_FALSE(Ground(ParseUtterance("a cube is left of a ball").value(), boxes, map, TestWhatModel(),
                      TestWhereModel(), {}).ok());
}

TEST(GroundingTest, WordsAsSeenFromACameraTurnWithIt) {
  const Scene scene = TwoCubesAndASphere();
  FeatureMap map;
  FuseRendered(scene, {0, 40}, map);
  std::vector<Box> boxes;
  for (const Object& o : scene.objects()) boxes.push_back(o.box);
  GroundingOptions options;
  options.view = CameraForView({180, 30}, Eigen::Vector3d::Zero(), 10, 160, 120);  // from behind: left is +x
  const Grounding g = Ground(ParseUtterance("the cube left of the blue cube").value(), boxes, map, TestWhatModel(),
                             TestWhereModel(), options).value();
  // The red cube is right of the blue one as seen from behind: no cube is
  // left of the blue cube but the blue cube itself, which cannot be both.
  EXPECT_TRUE(g.ranked.empty() || g.ranked[0].score < 0.1);
  const Box seen = AsSeenFrom(boxes[0], *options.view);
  EXPECT_NEAR(seen.center.x(), 1.5, 1e-9);
}

TEST(GroundInImageTest, FindsTheRedCubeInTheImage) {
  const WhatModel what2d =
      WhatModel::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/what2d.json").value(), "what2d.json").value();
  const Scene scene = TwoCubesAndASphere();
  const Framing framing = FrameScene(scene, 4.0 / 3);
  Frame frame;
  ASSERT_TRUE(TheRenderer().Render(scene, CameraForView({0, 40}, framing.target, framing.distance_m, 160, 120), frame).ok());
  std::vector<Box> boxes, rects;
  for (const Object& o : scene.objects()) boxes.push_back(o.box);
  const Grounding g = GroundInImage(ParseUtterance("the red cube").value(), boxes, frame.camera, frame.rgb, what2d,
                                    TestWhereModel(), rects).value();
  ASSERT_FALSE(g.ranked.empty());
  EXPECT_EQ(g.ranked[0].boxes[0], 0);
  ASSERT_EQ(rects.size(), 3u);
  EXPECT_LT(rects[0].center.x(), rects[1].center.x());  // the red cube is left in the image
}

// Each made-up referring expression parses, and by the relation rule only
// its target fits it; a relational one's anchor is the object it names.

}  // namespace
}  // namespace els
