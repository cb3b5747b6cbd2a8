#include "vision/grnn.h"

#include <gtest/gtest.h>

#include "tests/temp_path.h"
#include "tests/vision/render_helpers.h"
#include "world/generator.h"
#include "world/random.h"

namespace els {
namespace {

// Scenes of a few objects seen from four azimuths at 64 x 64.
std::vector<std::vector<GrnnView>> Scenes(int n, uint64_t seed) {
  std::vector<std::vector<GrnnView>> scenes;
  for (int s = 0; s < n; ++s) {
    GeneratorOptions g;
    g.num_objects = 3 + s % 3;
    const Scene scene = GenerateScene(g, seed + static_cast<uint64_t>(s)).value();
    std::vector<GrnnView> views;
    for (double az : {0.0, 90.0, 180.0, 270.0}) {
      const Camera camera = CameraForView(View{az, 35}, Eigen::Vector3d::Zero(), 10, 64, 64);
      Frame frame;
      EXPECT_TRUE(TheRenderer().Render(scene, camera, frame).ok());
      views.push_back({frame.rgb, camera});
    }
    scenes.push_back(std::move(views));
  }
  return scenes;
}

// Two views in, the view between them out.
std::vector<GrnnExample> Examples(const std::vector<std::vector<GrnnView>>& scenes) {
  std::vector<GrnnExample> examples;
  for (const auto& v : scenes)
    for (int k = 0; k < 4; ++k) examples.push_back({{v[k], v[(k + 2) % 4]}, v[(k + 1) % 4]});
  return examples;
}

GrnnOptions Tiny() {
  GrnnOptions o;
  o.image = 32;
  o.grid_xy = 16;
  o.grid_z = 8;
  o.channels = 8;
  o.ray_samples = 12;
  o.learning_rate = 3e-3;
  return o;
}

TEST(GrnnTest, LearningLowersTheHeldOutViewPredictionLoss) {
  const std::vector<GrnnExample> train = Examples(Scenes(6, 100)), test = Examples(Scenes(2, 900));
  auto grnn = Grnn::Create(Tiny()).value();
  EXPECT_GT(grnn->Parameters(), 1000);
  const double before = grnn->Loss(test).value();
  for (int step = 0; step < 60; ++step) {
    const size_t i = static_cast<size_t>(2 * step) % train.size();
    ASSERT_TRUE(grnn->Train(std::span(train).subspan(i, 2)).ok());
  }
  const double after = grnn->Loss(test).value();
  EXPECT_LT(after, 0.8 * before) << before << " -> " << after;
  // Against predicting the mean training target for every test target.
  auto tensor_mean = [](const std::vector<GrnnExample>& examples) {
    std::vector<double> mean(examples[0].target.rgb.pixels.size(), 0);
    for (const GrnnExample& e : examples)
      for (size_t i = 0; i < mean.size(); ++i) mean[i] += e.target.rgb.pixels[i] / 255.0 / examples.size();
    return mean;
  };
  const std::vector<double> mean = tensor_mean(train);
  double baseline = 0;
  for (const GrnnExample& e : test)
    for (size_t i = 0; i < mean.size(); ++i) baseline += std::abs(e.target.rgb.pixels[i] / 255.0 - mean[i]);
  baseline /= static_cast<double>(test.size() * mean.size());
  std::printf("held-out L1 %.4f -> %.4f; the mean training view %.4f (at 64 x 64)\n", before, after, baseline);
}

TEST(GrnnTest, TheSameSeedGivesTheSamePrediction) {
  const std::vector<GrnnExample> examples = Examples(Scenes(1, 7));
  auto a = Grnn::Create(Tiny()).value();
  auto b = Grnn::Create(Tiny()).value();
  ASSERT_TRUE(a->Train(std::span(examples).subspan(0, 2)).ok());
  ASSERT_TRUE(b->Train(std::span(examples).subspan(0, 2)).ok());
  const ImageRgb8 pa = a->Predict(examples[3]).value(), pb = b->Predict(examples[3]).value();
  EXPECT_EQ(pa.width, 32);
  EXPECT_EQ(pa.pixels, pb.pixels);
  EXPECT_FALSE(Grnn::Create(GrnnOptions{.image = 7}).ok());
}

TEST(GrnnTest, SavedWeightsPredictTheSameAfterLoading) {
  const std::vector<GrnnExample> examples = Examples(Scenes(1, 8));
  auto a = Grnn::Create(Tiny()).value();
  ASSERT_TRUE(a->Train(std::span(examples).subspan(0, 2)).ok());
  const std::string path = TempPath("grnn.pt").string();
  ASSERT_TRUE(a->Save(path).ok());
  GrnnOptions other = Tiny();
  other.seed = 99;  // different first weights, replaced by the loaded ones
  auto b = Grnn::Create(other).value();
  EXPECT_NE(a->Predict(examples[1]).value().pixels, b->Predict(examples[1]).value().pixels);
  ASSERT_TRUE(b->Load(path).ok());
  EXPECT_EQ(a->Predict(examples[1]).value().pixels, b->Predict(examples[1]).value().pixels);
  EXPECT_EQ(b->Load(TempPath("none.pt").string()).code(), StatusCode::kCorrupt);
  GrnnOptions wider = Tiny();
  wider.channels = 4;
  EXPECT_EQ(Grnn::Create(wider).value()->Load(path).code(), StatusCode::kCorrupt);
}

}  // namespace
}  // namespace els
