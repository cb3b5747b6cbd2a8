#include "world/size_model.h"

#include <gtest/gtest.h>

namespace els {
namespace {

// Three small cubes of two sizes, one large sphere: no bowls.
std::vector<SizeExample> Examples() {
  return {{Shape::kCube, SizeClass::kSmall, {0.3, 0.3, 0.3}},
          {Shape::kCube, SizeClass::kSmall, {0.4, 0.4, 0.4}},
          {Shape::kCube, SizeClass::kSmall, {0.35, 0.35, 0.35}},
          {Shape::kSphere, SizeClass::kLarge, {0.7, 0.7, 0.7}}};
}

TEST(SizeModelTest, LearnsEachKindsMeanAndSpread) {
  const SizeModel model = SizeModel::Train(Examples()).value();
  EXPECT_EQ(model.Count(Shape::kCube, SizeClass::kSmall), 3);
  EXPECT_NEAR(model.Mean(Shape::kCube, SizeClass::kSmall).x(), 0.35, 1e-12);
  // A kind that never varied is drawn exactly; one never seen gets its nominal size.
  Rng rng(1);
  EXPECT_EQ(model.Sample(Shape::kSphere, SizeClass::kLarge, rng).half_extents, Eigen::Vector3d(0.7, 0.7, 0.7));
  const SizeDraw bowl = model.Sample(Shape::kBowl, SizeClass::kSmall, rng);
  EXPECT_EQ(bowl.half_extents, HalfExtents(Shape::kBowl, SizeClass::kSmall));
  double sum = 0, square = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double x = model.Sample(Shape::kCube, SizeClass::kSmall, rng).half_extents.x();
    sum += x;
    square += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(square / n - mean * mean);
  EXPECT_NEAR(mean, 0.35, 0.005);
  EXPECT_NEAR(sd, std::sqrt(0.05 * 0.05 * 2 / 3), 0.005);
}

TEST(SizeModelTest, OpenAttributesFollowTheTrainingCounts) {
  const SizeModel model = SizeModel::Train(Examples()).value();
  Rng rng(2);
  int cubes = 0;
  for (int i = 0; i < 4000; ++i) cubes += model.Sample(std::nullopt, std::nullopt, rng).shape == Shape::kCube;
  EXPECT_NEAR(cubes / 4000.0, 0.75, 0.03);
  // "a large thing": only the large sphere was seen.
  EXPECT_EQ(model.Sample(std::nullopt, SizeClass::kLarge, rng).shape, Shape::kSphere);
}

TEST(SizeModelTest, SameSeedSameDraws) {
  const SizeModel model = SizeModel::Train(Examples()).value();
  Rng a(5), b(5);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(model.Sample(std::nullopt, std::nullopt, a).half_extents, model.Sample(std::nullopt, std::nullopt, b).half_extents);
}

TEST(SizeModelTest, JsonRoundTripAndErrors) {
  const SizeModel model = SizeModel::Train(Examples()).value();
  const SizeModel back = SizeModel::FromJson(model.ToJson(), "m.json").value();
  EXPECT_EQ(back.ToJson(), model.ToJson());
  EXPECT_EQ(SizeModel::FromJson(R"({"format":"els-size","kinds":[{"shape":"cub","size":"small","count":1,)"
                                R"("mean":[1,1,1],"sigma":[0,0,0]}]})", "m.json").status().message(),
            "m.json: kinds[0].shape: expected \"cube\", \"sphere\", \"cylinder\" or \"bowl\", got \"cub\" (did you mean \"cube\"?)");
  EXPECT_FALSE(SizeModel::FromJson(R"({"format":"els-where","kinds":[]})", "m.json").ok());
  EXPECT_FALSE(SizeModel::Train({}).ok());
}

}  // namespace
}  // namespace els
