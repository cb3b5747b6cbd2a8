#include "vision/grounding.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// Two cubes and a red sphere in a row along x, a yellow cylinder behind, between the cubes.
Scene ARow() {
  Scene scene;
  scene.Add(MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, -2.5, 0, 0.3));
  scene.Add(MakeObject(Shape::kCube, Color::kBlue, SizeClass::kLarge, Material::kMetal, 0, 0, 0.2));
  scene.Add(MakeObject(Shape::kSphere, Color::kRed, SizeClass::kSmall, Material::kMetal, 2.5, 0, 0));
  scene.Add(MakeObject(Shape::kCylinder, Color::kYellow, SizeClass::kLarge, Material::kRubber, -1.25, 2.5, 0));
  return scene;
}

class SetGroundingTest : public testing::Test {
 protected:
  void SetUp() override {
    FuseRendered(scene_, {0, 40}, map_);
    for (const Object& o : scene_.objects()) boxes_.push_back(o.box);
  }
  Grounding Ground(const char* text, const GroundingOptions& options = {}) {
    StatusOr<DependencyTree> tree = ParseUtterance(text);
    EXPECT_TRUE(tree.ok()) << tree.status().message();
    StatusOr<Grounding> g = els::Ground(*tree, boxes_, map_, TestWhatModel(), TestWhereModel(), options);
    EXPECT_TRUE(g.ok()) << text << ": " << g.status().message();
    return g.ok() ? *g : Grounding{};
  }
  // The one box a singular phrase names, or -1.
  int One(const char* text, const GroundingOptions& options = {}) {
    const Grounding g = Ground(text, options);
    return g.ranked.empty() || g.ambiguous || g.plural ? -1 : g.ranked[0].boxes[g.referent];
  }
  std::vector<int> Set(const char* text, const GroundingOptions& options = {}) {
    std::vector<int> members = Ground(text, options).members;
    std::sort(members.begin(), members.end());
    return members;
  }
  Scene scene_ = ARow();
  FeatureMap map_;
  std::vector<Box> boxes_;
};

TEST_F(SetGroundingTest, PluralsAreEveryMemberAndNumbersMustMatch) {
  EXPECT_EQ(Set("the cubes"), (std::vector<int>{0, 1}));
  EXPECT_TRUE(Ground("the cubes").plural);
  EXPECT_EQ(Set("both cubes"), (std::vector<int>{0, 1}));
  EXPECT_EQ(Set("the red thing(s)"), (std::vector<int>{0, 2}));
  EXPECT_EQ(Set("the things in front of the cylinder"), (std::vector<int>{0, 1, 2}));
  const Grounding three = Ground("the three cubes");
  EXPECT_TRUE(three.members.empty());
  EXPECT_EQ(three.problem, "2 fit \"the three cubes\", not 3");
  const Grounding none = Ground("the cubes behind the cylinder");
  EXPECT_TRUE(none.members.empty());
  EXPECT_TRUE(none.ranked.empty());
}

TEST_F(SetGroundingTest, OrdinalsCountAlongTheReadingFrame) {
  EXPECT_EQ(One("the first cube from the left"), 0);
  EXPECT_EQ(One("the second one of the cube(s) from left"), 1);
  EXPECT_EQ(One("the first one of the thing(s) from right"), 2);
  EXPECT_EQ(One("the first object from the back"), 3);
  EXPECT_EQ(One("the second object from the left that is in front of the cylinder"), 1);
  EXPECT_EQ(One("the last cube from the right"), 0);
  EXPECT_EQ(One("the last thing"), 2);
  EXPECT_EQ(One("the rightmost cube"), 1);
  EXPECT_EQ(One("the 2nd object on the left"), 3);
  const Grounding ninth = Ground("the ninth cube from the left");
  EXPECT_TRUE(ninth.ranked.empty());
  EXPECT_EQ(ninth.problem, "\"the ninth cube from the left\": 2 fit, so there is no ninth from the left");
  // Seen from behind, left is +x.
  GroundingOptions behind;
  behind.view = CameraForView({180, 30}, Eigen::Vector3d::Zero(), 12, 160, 120);
  EXPECT_EQ(One("the first cube from the left", behind), 1);
  EXPECT_EQ(One("the first object from the front", behind), 3);
}

TEST_F(SetGroundingTest, SameAsOtherAndOrAndIs) {
  EXPECT_EQ(Set("any other things of the same color as the red cube"), (std::vector<int>{2}));
  EXPECT_EQ(Set("any other object(s) that have the same material as the blue cube"), (std::vector<int>{2}));
  EXPECT_EQ(Set("the things that are the same size as the cylinder"), (std::vector<int>{0, 1}));
  EXPECT_EQ(Set("the objects that are either blue cubes or yellow things"), (std::vector<int>{1, 3}));
  EXPECT_EQ(Set("the red things that are the first one of the object(s) from left or cylinders"), (std::vector<int>{0}));
  EXPECT_EQ(Set("the things that are both right of the red cube and left of the red sphere"), (std::vector<int>{1, 3}));
  EXPECT_EQ(One("Find the yellow cylinder; the sphere that is in front of it"), 2);
  EXPECT_EQ(One("the thing closest to the red sphere"), 1);
  EXPECT_EQ(One("the thing that is farthest from the red sphere"), 0);
  EXPECT_EQ(One("the cube nearest the cylinder that is behind the red cube"), 0);
  EXPECT_EQ(Set("Look at the blue cube; the thing(s) that are left of it"), (std::vector<int>{0, 3}));
}

TEST_F(SetGroundingTest, ItFromBeforeTheUtteranceIsTheDiscourse) {
  GroundingOptions options;
  options.discourse = {1};
  EXPECT_EQ(One("the cube left of it", options), 0);
  EXPECT_EQ(One("the other cube", options), 0);
  EXPECT_EQ(Set("the things right of it", options), (std::vector<int>{2}));
  // "any other ... of the same colour as" leaves out its anchor, not the discourse.
  options.discourse = {2};
  EXPECT_EQ(Set("any other things of the same color as the red cube", options), (std::vector<int>{2}));
  const StatusOr<Grounding> nothing =
      els::Ground(ParseUtterance("the cube left of it").value(), boxes_, map_, TestWhatModel(), TestWhereModel(), {});
  ASSERT_FALSE(nothing.ok());
  EXPECT_EQ(nothing.status().message(), "\"it\" refers to nothing: nothing has been named before it (ground a phrase first)");
}

}  // namespace
}  // namespace els
