#include "world/imagination.h"

#include <gtest/gtest.h>

#include "lang/parser.h"
#include "world/generator.h"
#include "world/intersection.h"
#include "world/relations.h"
#include "tests/world/test_models.h"

namespace els {
namespace {

const WhereModel& Model() { return TestWhereModel(); }

// Seven objects in a chain: longer than any training description (two).
constexpr char kChain[] =
    "a red cube is left of a blue sphere, a green cylinder is behind the blue sphere, a yellow cube is right of "
    "the green cylinder, a purple sphere is in front of the yellow cube, a cyan cylinder is left behind the purple "
    "sphere, a gray cube is right in front of the cyan cylinder";

TEST(ImaginationTest, PlacesEachObjectByItsRelationWithoutOverlap) {
  const DependencyTree tree = ParseUtterance(kChain).value();
  int held = 0, total = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    ImagineOptions options;
    options.seed = seed;
    const Imagination im = Imagine(tree, Model(), TestSizeModel(), options).value();
    ASSERT_EQ(im.scene.size(), 7u);
    EXPECT_EQ(im.scene.object(0).color, Color::kRed);
    EXPECT_EQ(im.scene.object(0).shape, Shape::kCube);
    for (const Relation& r : tree.relations) {
      ++total;
      held += Holds(r.name, im.scene.object(tree.mentions[r.subject].object),
                    im.scene.object(tree.mentions[r.object].object));
    }
    if (im.crowded == 0) {
      for (size_t i = 0; i < im.scene.size(); ++i)
        for (size_t j = i + 1; j < im.scene.size(); ++j)
          EXPECT_LE(Iou3d(im.scene.object(i).box, im.scene.object(j).box), 0.1);
    }
  }
  // Every relation here anchors a placement, so G_S's samples decide them.
  EXPECT_GT(held, total * 0.85) << held << " of " << total;
}

TEST(ImaginationTest, SameSeedSameCanvas) {
  const DependencyTree tree = ParseUtterance(kChain).value();
  ImagineOptions options;
  options.seed = 9;
  EXPECT_EQ(Imagine(tree, Model(), TestSizeModel(), options)->scene, Imagine(tree, Model(), TestSizeModel(), options)->scene);
}

TEST(ImaginationTest, OnlyDescriptions) {
  EXPECT_EQ(Imagine(ParseUtterance("the cube left of the ball").value(), Model(), TestSizeModel(), {}).status().message(),
            "only a description can be imagined; this is a referring expression");

}

TEST(ImaginationTest, AContainerIsDrawnFirstAndWhatIsInItRestsOnItsFloor) {
  const DependencyTree tree = ParseUtterance("a small cube is in a large bowl, a sphere is on the cube").value();
  for (uint64_t seed = 0; seed < 10; ++seed) {
    ImagineOptions options;
    options.seed = seed;
    const Imagination im = Imagine(tree, Model(), TestSizeModel(), options).value();
    ASSERT_EQ(im.scene.size(), 3u);
    EXPECT_EQ(im.scene.object(1).shape, Shape::kBowl);
    EXPECT_TRUE(Holds("in", im.scene.object(0), im.scene.object(1))) << seed;
    EXPECT_TRUE(Holds("on", im.scene.object(2), im.scene.object(0))) << seed;
    EXPECT_EQ(im.samples, 0);  // nothing here is placed by G_S
  }
}

}  // namespace
}  // namespace els
