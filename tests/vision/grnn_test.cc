#include "vision/grnn.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>

#include "tests/temp_path.h"
#include "tests/vision/render_helpers.h"
#include "vision/learned_map.h"
#include "world/generator.h"
#include "world/random.h"

namespace els {
namespace {

// Scene s of a set made from `seed`: three to five objects.
Scene TestScene(int s, uint64_t seed) {
  GeneratorOptions g;
  g.num_objects = 3 + s % 3;
  return GenerateScene(g, seed + static_cast<uint64_t>(s)).value();
}

// TestScenes seen from four azimuths at 64 x 64.
std::vector<std::vector<GrnnView>> Scenes(int n, uint64_t seed) {
  std::vector<std::vector<GrnnView>> scenes;
  for (int s = 0; s < n; ++s) {
    const Scene scene = TestScene(s, seed);
    std::vector<GrnnView> views;
    for (double az : {0.0, 90.0, 180.0, 270.0}) {
      const Camera camera = CameraForView(View{az, 35}, Eigen::Vector3d::Zero(), 10, 64, 64);
      Frame frame;
      EXPECT_TRUE(TheRenderer().Render(scene, camera, frame).ok());
      views.push_back({frame.rgb, frame.depth, camera});
    }
    scenes.push_back(std::move(views));
  }
  return scenes;
}

// Two views in, the view between them out.
std::vector<GrnnExample> Examples(const std::vector<std::vector<GrnnView>>& scenes) {
  std::vector<GrnnExample> examples;
  for (const auto& v : scenes)
    for (int k = 0; k < 4; ++k) examples.push_back({{v[k], v[(k + 2) % 4]}, v[(k + 1) % 4], {}});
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
  const GrnnLoss before = grnn->Loss(test).value();
  for (int step = 0; step < 150; ++step) {
    const size_t i = static_cast<size_t>(2 * step) % train.size();
    ASSERT_TRUE(grnn->Train(std::span(train).subspan(i, 2)).ok());
  }
  EXPECT_EQ(grnn->steps(), 150);
  const GrnnLoss after = grnn->Loss(test).value();
  EXPECT_LT(after.rgb, 0.9 * before.rgb) << before.rgb << " -> " << after.rgb;
  EXPECT_LT(after.depth, 0.8 * before.depth) << before.depth << " -> " << after.depth;
  EXPECT_LT(after.occupancy, 0.9 * before.occupancy) << before.occupancy << " -> " << after.occupancy;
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
  EXPECT_LT(after.rgb, 0.95 * baseline);
  std::printf("held-out L1 %.4f -> %.4f, depth %.3f -> %.3f m, occupancy cross-entropy %.3f -> %.3f; the mean training "
              "view %.4f (at 64 x 64)\n",
              before.rgb, after.rgb, before.depth, after.depth, before.occupancy, after.occupancy, baseline);
}

// Examples(Scenes(n, seed)) with which voxels of Tiny()'s grid lie inside
// each scene's objects.
std::vector<GrnnExample> WithSolids(int n, uint64_t seed) {
  std::vector<GrnnExample> examples = Examples(Scenes(n, seed));
  for (int s = 0; s < n; ++s) {
    const Scene scene = TestScene(s, seed);
    std::vector<Solid> solids;
    for (const Object& o : scene.objects()) solids.push_back({o.shape, o.box});
    std::vector<float> truth;
    for (bool in : SolidVoxels(Tiny(), solids)) truth.push_back(in ? 1.0f : 0.0f);
    for (int k = 0; k < 4; ++k) examples[static_cast<size_t>(4 * s + k)].solid = truth;
  }
  return examples;
}

TEST(GrnnTest, LearningFromSolidsFindsTheHeldOutObjects) {
  const std::vector<GrnnExample> train = WithSolids(6, 100), test = WithSolids(2, 900);
  auto grnn = Grnn::Create(Tiny()).value();
  const GrnnLoss before = grnn->Loss(test).value();
  for (int step = 0; step < 300; ++step) {
    const size_t i = static_cast<size_t>(2 * step) % train.size();
    ASSERT_TRUE(grnn->Train(std::span(train).subspan(i, 2)).ok());
  }
  const GrnnLoss after = grnn->Loss(test).value();
  EXPECT_LT(after.solid, 0.5 * before.solid) << before.solid << " -> " << after.solid;
  // Held out, the voxels inside objects score well above the others.
  double inside = 0, outside = 0, n_in = 0, n_out = 0;
  for (const GrnnExample& e : test) {
    const std::vector<float> p = grnn->Occupancy(e.inputs).value();
    for (size_t v = 0; v < p.size(); ++v) {
      (e.solid[v] > 0 ? inside : outside) += p[v];
      (e.solid[v] > 0 ? n_in : n_out) += 1;
    }
  }
  inside /= n_in;
  outside /= n_out;
  EXPECT_GT(inside, 2 * outside);
  std::printf("mean occupancy inside objects %.3f, outside %.3f\n", inside, outside);
  EXPECT_EQ(grnn->Loss(Examples(Scenes(1, 900))).value().solid, 0);  // none without solids
  GrnnExample wrong = test[0];
  wrong.solid.pop_back();
  EXPECT_EQ(grnn->Train(std::span(&wrong, 1)).status().code(), StatusCode::kInvalidArgument);
  std::printf("held-out solid cross-entropy %.3f -> %.3f\n", before.solid, after.solid);
}

TEST(GrnnTest, TheSameSeedGivesTheSamePrediction) {
  const std::vector<GrnnExample> examples = Examples(Scenes(1, 7));
  auto a = Grnn::Create(Tiny()).value();
  auto b = Grnn::Create(Tiny()).value();
  ASSERT_TRUE(a->Train(std::span(examples).subspan(0, 2)).ok());
  ASSERT_TRUE(b->Train(std::span(examples).subspan(0, 2)).ok());
  const ImageRgb8 pa = a->Predict(examples[3].inputs, examples[3].target.camera).value(), pb = b->Predict(examples[3].inputs, examples[3].target.camera).value();
  EXPECT_EQ(pa.width, 32);
  EXPECT_EQ(pa.pixels, pb.pixels);
  EXPECT_FALSE(Grnn::Create(GrnnOptions{.image = 7}).ok());
}

TEST(GrnnTest, SavedWeightsPredictTheSameAfterLoading) {
  const std::vector<GrnnExample> examples = Examples(Scenes(1, 8));
  auto a = Grnn::Create(Tiny()).value();
  ASSERT_TRUE(a->Train(std::span(examples).subspan(0, 2)).ok());
  const std::string path = TempPath("grnn.pt").string();
  a->set_recipe(R"({"command": "train grnn"})");
  ASSERT_TRUE(a->Save(path).ok());
  GrnnOptions other = Tiny();
  other.seed = 99;  // different first weights, replaced by the loaded ones
  auto b = Grnn::Create(other).value();
  EXPECT_NE(a->Predict(examples[1].inputs, examples[1].target.camera).value().pixels, b->Predict(examples[1].inputs, examples[1].target.camera).value().pixels);
  ASSERT_TRUE(b->Load(path).ok());
  EXPECT_EQ(a->Predict(examples[1].inputs, examples[1].target.camera).value().pixels, b->Predict(examples[1].inputs, examples[1].target.camera).value().pixels);
  EXPECT_EQ(b->steps(), 1);
  EXPECT_EQ(b->recipe(), a->recipe());
  EXPECT_EQ(b->Load(TempPath("none.pt").string()).code(), StatusCode::kCorrupt);
  GrnnOptions wider = Tiny();
  wider.channels = 4;
  EXPECT_EQ(Grnn::Create(wider).value()->Load(path).code(), StatusCode::kCorrupt);
}

// Saving after 3 steps and going on from the file gives the weights of 6
// steps in one go, bit for bit: the optimiser's state is saved too.
TEST(GrnnTest, ResumingFromSavedWeightsEqualsTrainingOnce) {
  const std::vector<GrnnExample> examples = Examples(Scenes(2, 11));
  auto once = Grnn::Create(Tiny()).value();
  for (int k = 0; k < 6; ++k) ASSERT_TRUE(once->Train(std::span(examples).subspan(k, 2)).ok());
  auto first = Grnn::Create(Tiny()).value();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(first->Train(std::span(examples).subspan(k, 2)).ok());
  const std::string path = TempPath("half.pt").string();
  ASSERT_TRUE(first->Save(path).ok());
  auto resumed = Grnn::Create(Tiny()).value();
  ASSERT_TRUE(resumed->Load(path).ok());
  for (int k = 3; k < 6; ++k) ASSERT_TRUE(resumed->Train(std::span(examples).subspan(k, 2)).ok());
  EXPECT_EQ(resumed->steps(), 6);
  EXPECT_EQ(resumed->Weights(), once->Weights());
}

TEST(GrnnTest, OccupancyIsOneValueAVoxelInZeroToOne) {
  const std::vector<std::vector<GrnnView>> scenes = Scenes(1, 12);
  auto grnn = Grnn::Create(Tiny()).value();
  const std::vector<float> p = grnn->Occupancy(std::span(scenes[0]).subspan(0, 2)).value();
  ASSERT_EQ(p.size(), 16u * 16u * 8u);
  for (float v : p) ASSERT_TRUE(v >= 0 && v <= 1) << v;
  GrnnOptions rgbd = Tiny();
  rgbd.depth_input = true;
  auto with_depth = Grnn::Create(rgbd).value();
  EXPECT_TRUE(with_depth->Occupancy(std::span(scenes[0]).subspan(0, 2)).ok());
  GrnnView no_depth = scenes[0][0];
  no_depth.depth = ImageDepth();
  EXPECT_EQ(with_depth->Occupancy(std::span(&no_depth, 1)).status().code(), StatusCode::kInvalidArgument);
  GrnnView wrong = scenes[0][0];
  wrong.depth = ImageDepth(10, 10, 1);
  EXPECT_EQ(grnn->Occupancy(std::span(&wrong, 1)).status().code(), StatusCode::kInvalidArgument);
}

// Two ranks on loopback, each a half of the batch, stay equal to each other
// and to one process trained on the whole batch.
TEST(GrnnTest, TwoRanksTrainAsOneProcessOnTheirJointBatch) {
  const std::vector<GrnnExample> examples = Examples(Scenes(2, 13));
  constexpr int kSteps = 4;
  auto one = Grnn::Create(Tiny()).value();
  const std::vector<float> start = one->Weights();
  std::vector<GrnnLoss> one_losses;
  for (int k = 0; k < kSteps; ++k) one_losses.push_back(one->Train(std::span(examples).subspan(2 * k, 2)).value());
  GrnnOptions other = Tiny();
  other.seed = 5;  // rank 1's own first weights are replaced by rank 0's
  std::unique_ptr<Grnn> ranks[2] = {Grnn::Create(Tiny()).value(), Grnn::Create(other).value()};
  std::vector<GrnnLoss> rank_losses[2];
  const int port = 29400 + static_cast<int>(::getpid() % 500);
  auto run = [&](int r) {
    GrnnGroup g{.rank = r, .ranks = 2, .port = port, .timeout_s = 60};
    ASSERT_TRUE(ranks[r]->Join(g).ok());
    for (int k = 0; k < kSteps; ++k) {
      ASSERT_FALSE(ranks[r]->AnyStops(false).value());
      rank_losses[r].push_back(ranks[r]->Train(std::span(examples).subspan(2 * k + r, 1)).value());
    }
    EXPECT_EQ(ranks[r]->AnyStops(r == 1).value(), true);  // one rank stopping stops both
  };
  std::thread t1(run, 1);
  run(0);
  t1.join();
  const std::vector<float> a = ranks[0]->Weights(), b = ranks[1]->Weights(), c = one->Weights();
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), c.size());
  double moved = 0, apart = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    moved = std::max(moved, static_cast<double>(std::abs(c[i] - start[i])));
    apart = std::max(apart, static_cast<double>(std::abs(a[i] - c[i])));
  }
  EXPECT_LT(apart, 0.01 * moved) << "the group's weights are " << apart << " from one process's, which moved " << moved;
  for (int k = 0; k < kSteps; ++k) {
    EXPECT_NEAR(rank_losses[0][k].rgb, one_losses[k].rgb, 1e-4);
    EXPECT_EQ(rank_losses[0][k].rgb, rank_losses[1][k].rgb);
  }
  std::printf("two ranks against one process after %d steps: weights %.2g apart (moved %.2g)\n", kSteps, apart, moved);
}

TEST(GrnnTest, JoiningAGroupNobodyServesTimesOut) {
  auto grnn = Grnn::Create(Tiny()).value();
  GrnnGroup g{.rank = 1, .ranks = 2, .port = 29399, .timeout_s = 1};
  EXPECT_EQ(grnn->Join(g).code(), StatusCode::kIoError);
  EXPECT_EQ(grnn->Join(GrnnGroup{.rank = 2, .ranks = 2}).code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace els
