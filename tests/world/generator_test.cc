#include "world/generator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/intersection.h"

namespace els {
namespace {

TEST(GeneratorTest, SameSeedSameSceneOtherSeedOtherScene) {
  GeneratorOptions options;
  StatusOr<Scene> a = GenerateScene(options, 7), b = GenerateScene(options, 7), c = GenerateScene(options, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_NE(*a, *c);
  EXPECT_EQ(a->size(), 6u);
}

TEST(GeneratorTest, ScenesFollowClevrPlacementRules) {
  GeneratorOptions options;
  options.num_objects = 10;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    StatusOr<Scene> scene = GenerateScene(options, seed);
    ASSERT_TRUE(scene.ok()) << scene.status().message();
    ASSERT_EQ(scene->size(), 10u);
    for (size_t i = 0; i < scene->size(); ++i) {
      const Object& a = scene->object(i);
      EXPECT_LE(std::abs(a.box.center.x()), 3.0);
      EXPECT_LE(std::abs(a.box.center.y()), 3.0);
      EXPECT_DOUBLE_EQ(a.box.center.z(), a.box.half_extents.z());  // on the ground
      EXPECT_NE(a.shape, Shape::kBowl);
      for (size_t j = i + 1; j < scene->size(); ++j) {
        const Object& b = scene->object(j);
        const double dx = a.box.center.x() - b.box.center.x(), dy = a.box.center.y() - b.box.center.y();
        EXPECT_GE(std::hypot(dx, dy) - Radius(a.size) - Radius(b.size), 0.25) << seed;
        EXPECT_GE(std::abs(dx), 0.4) << "left/right margin, seed " << seed;
        EXPECT_GE(std::abs(dy), 0.4) << "front/behind margin, seed " << seed;
        EXPECT_FALSE(Interpenetrate(a.box, b.box));
      }
    }
  }
}

TEST(GeneratorTest, RejectsCountsOutOfRange) {
  GeneratorOptions options;
  options.num_objects = 0;
  StatusOr<Scene> s = GenerateScene(options, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "number of objects must be from 1 to 10, got 0");
}

TEST(GeneratorTest, GivesUpWithAClearMessageWhenObjectsCannotFit) {
  GeneratorOptions options;
  options.num_objects = 10;
  options.half_width_m = 1.0;
  options.max_restarts = 5;
  StatusOr<Scene> s = GenerateScene(options, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "could not place 10 objects in 5 attempts; ask for fewer objects");
}

TEST(GeneratorTest, StopsWhenInterrupted) {
  GeneratorOptions options;
  options.interrupted = [] { return true; };
  StatusOr<Scene> s = GenerateScene(options, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kInterrupted);
}

}  // namespace
}  // namespace els
