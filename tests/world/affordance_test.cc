#include "world/affordance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lang/parser.h"
#include "tests/world/test_models.h"

namespace els {
namespace {

StatusOr<Affordance> Judge(const char* text, uint64_t seed = 0) {
  AffordOptions options;
  options.seed = seed;
  return Afford(ParseUtterance(text).value(), TestWhereModel(), TestSizeModel(), options);
}

TEST(AffordanceTest, ConsistentDescriptionsAreAffordable) {
  for (const char* text : {"a cube is left of a ball",
                           "a cube is left of a ball and behind a bowl, the ball is right of the bowl",
                           "a red cube is left behind a blue ball, a green cylinder is right of the blue ball, "
                           "the green cylinder is right of the red cube"}) {
    StatusOr<Affordance> a = Judge(text);
    ASSERT_TRUE(a.ok()) << a.status().message();
    EXPECT_TRUE(a->affordable) << text;
    EXPECT_TRUE(a->conflict.empty());
  }
}

TEST(AffordanceTest, ContradictionsAreImpossibleAndTheConflictIsMinimal) {
  // Relation 0 (the ball is behind the bowl) is not part of the cycle on x.
  StatusOr<Affordance> a = Judge(
      "a ball is behind a bowl, a cube is left of the ball, the ball is left of a cylinder, the cylinder is left of "
      "the cube");
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_FALSE(a->affordable);
  EXPECT_EQ(a->tries, 200);
  EXPECT_EQ(a->conflict, (std::vector<int>{1, 2, 3}));
  StatusOr<Affordance> b = Judge("a cube is left of a ball, the ball is left of the cube");
  ASSERT_TRUE(b.ok());
  EXPECT_FALSE(b->affordable);
  EXPECT_EQ(b->conflict, (std::vector<int>{0, 1}));
}

// "in" and "on": the rule decides containment, Bullet decides whether a stack
// stands.
TEST(AffordanceTest, ContainmentAndSupport) {
  for (const char* text : {"a small cube is in a large bowl", "a small cube is on a large cube",
                           "a large cube is on a small cylinder", "a small red cube is in a large bowl, the bowl is on a large cube",
                           "a small sphere is in a large bowl, a cube is left of the bowl"}) {
    StatusOr<Affordance> a = Judge(text);
    ASSERT_TRUE(a.ok()) << a.status().message();
    EXPECT_TRUE(a->affordable) << text;
  }
  for (const char* text : {"a large cube is in a small bowl", "a bowl is in a cube", "a cube is on a sphere",
                           "a small cube is on a large sphere"}) {
    StatusOr<Affordance> a = Judge(text);
    ASSERT_TRUE(a.ok()) << a.status().message();
    EXPECT_FALSE(a->affordable) << text;
    EXPECT_EQ(a->conflict, std::vector<int>{0}) << text;
  }
}

TEST(AffordanceTest, AnAffordableStackIsShownAsItSettled) {
  StatusOr<Affordance> a = Judge("a small cube is in a large bowl");
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(a->affordable);
  const Box& cube = a->best.object(0).box;
  const Box& bowl = a->best.object(1).box;
  EXPECT_LT((cube.center - bowl.center).head<2>().norm(), 0.7 - 0.35 * std::sqrt(2.0));
  // On the bowl's floor (0.1 r thick), within a few millimetres of settling.
  EXPECT_NEAR(cube.center.z(), 0.07 + 0.35, 0.01);
}

TEST(AffordanceTest, SameSeedSameVerdictAndCanvas) {
  const char* text = "a cube is left of a ball and behind a bowl, the ball is right of the bowl";
  EXPECT_EQ(Judge(text, 3)->best, Judge(text, 3)->best);
  EXPECT_EQ(Judge(text, 3)->tries, Judge(text, 3)->tries);
}

}  // namespace
}  // namespace els
