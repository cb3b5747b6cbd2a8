#include "vision/flat_space.h"

#include <gtest/gtest.h>

#include "lang/parser.h"
#include "tests/world/test_models.h"
#include "world/relations.h"

namespace els {
namespace {

struct FlatModels {
  WhereModel where;
  SizeModel sizes;
};

const FlatModels& Flat() {
  static const FlatModels models = [] {
    std::vector<WhereExample> pairs;
    std::vector<SizeExample> objects;
    for (const Scene& scene : TestScenes()) {
      const std::vector<WhereExample> p = FlatPairExamples(scene);
      pairs.insert(pairs.end(), p.begin(), p.end());
      const std::vector<SizeExample> o = SizeExamples(FlatScene(scene));
      objects.insert(objects.end(), o.begin(), o.end());
    }
    WhereTrainingOptions options;
    options.max_examples = 2000;
    return FlatModels{WhereModel::Train(pairs, options).value(), SizeModel::Train(objects).value()};
  }();
  return models;
}

Box Unit(double x, double y) { return Box{{x, y, 0}, {0.5, 0.5, 0}, 0}; }

TEST(FlatSpaceTest, Iou2dOfHandComputedRectangles) {
  EXPECT_NEAR(Iou2d(Unit(0, 0), Unit(0.5, 0)), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(Iou2d(Unit(0, 0), Unit(0.5, 0.5)), 0.25 / 1.75, 1e-12);
  EXPECT_EQ(Iou2d(Unit(0, 0), Unit(1, 0)), 0.0);  // edges touch
  EXPECT_EQ(Iou2d(Unit(0, 0), Unit(3, 0)), 0.0);
  const Box inner{{0.1, 0, 0}, {0.2, 0.1, 0}, 0};
  EXPECT_NEAR(Iou2d(Unit(0, 0), inner), 0.08, 1e-12);
}

TEST(FlatSpaceTest, FlatBoxesKeepLeftAndBehindAsImageDirections) {
  const Box origin{{0, 0, 0.35}, {0.35, 0.35, 0.35}, 0};
  const Box flat = FlatBox(origin);
  EXPECT_NEAR(flat.center.x(), 0, 1e-9);  // the reference view looks at the origin along +y
  EXPECT_EQ(flat.half_extents.z(), 0);
  EXPECT_GT(flat.half_extents.x(), 0.35);  // its front corners are nearer than the origin
  Box left = origin, behind = origin;
  left.center.x() = -2;
  behind.center.y() = 2;
  EXPECT_LT(FlatBox(left).center.x(), -1.5);
  EXPECT_GT(FlatBox(behind).center.y(), flat.center.y() + 0.5);
  EXPECT_LT(FlatBox(behind).half_extents.x(), flat.half_extents.x());  // farther, smaller
}

TEST(FlatSpaceTest, FlatCanvasesAreSeededAndMostlySatisfyTheirRelations) {
  const DependencyTree tree =
      ParseUtterance("a red cube is left of a blue sphere, a green cylinder is behind the blue sphere").value();
  int held = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Scene canvas = ImagineFlat(tree, Flat().where, Flat().sizes, seed).value();
    ASSERT_EQ(canvas.size(), 3u);
    EXPECT_EQ(canvas.object(0).color, Color::kRed);
    held += Flat().where.Probability("left", canvas.object(0).box, canvas.object(1).box).value() > 0.5;
    held += Flat().where.Probability("behind", canvas.object(2).box, canvas.object(1).box).value() > 0.5;
  }
  EXPECT_GT(held, 34);
  EXPECT_EQ(ImagineFlat(tree, Flat().where, Flat().sizes, 3).value(), ImagineFlat(tree, Flat().where, Flat().sizes, 3).value());
  EXPECT_EQ(ImagineFlat(ParseUtterance("a cube is in a bowl").value(), Flat().where, Flat().sizes, 0).status().message(),
            "the 2D baseline knows only directions, not \"in\"");
}

TEST(FlatSpaceTest, TheBaselineJudgesDirectionsToo) {
  const CanvasSpace space = Space2d(Flat().where, Flat().sizes, 0.5);
  const AffordOptions options;
  EXPECT_TRUE(Afford(ParseUtterance("a cube is left of a ball and behind a cylinder").value(), space, options)->affordable);
  const Affordance cycle =
      Afford(ParseUtterance("a cube is left of a ball, the ball is left of the cube").value(), space, options).value();
  EXPECT_FALSE(cycle.affordable);
  EXPECT_EQ(cycle.conflict, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace els
