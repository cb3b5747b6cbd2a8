#include "vision/what_model.h"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "tests/vision/what_helpers.h"
#include "world/generator.h"

namespace els {
namespace {

// Each visible object of `scenes` held-out generated scenes, scene s seen
// from view(s), with its crop's features.
void ForEachHeldOutCrop(int scenes, const std::function<View(uint64_t)>& view,
                        const std::function<void(const Object&, const Eigen::VectorXf&)>& visit) {
  for (uint64_t seed = 0; seed < static_cast<uint64_t>(scenes); ++seed) {
    const Scene scene = GenerateScene(GeneratorOptions{}, 900 + seed).value();
    FeatureMap map;
    std::vector<int> visible;
    FuseRendered(scene, view(seed), map, &visible);
    for (int i : visible) visit(scene.object(i), CropFeatures(map, scene.object(i).box));
  }
}

TEST(WhatModelTest, NamesColoursAndShapesOfHeldOutScenes) {
  int right = 0, total = 0;
  // At an elevation not trained on.
  ForEachHeldOutCrop(6, [](uint64_t seed) { return View{45.0 * seed, 30}; }, [&](const Object& o, const Eigen::VectorXf& f) {
    for (const std::string& word : {std::string(Name(o.color)), std::string(Name(o.shape))}) {
      ++total;
      right += TestWhatModel().WordProbability(word, f).value() > 0.5;
    }
  });
  EXPECT_GE(right, total * 85 / 100) << right << " of " << total;
}

// Brown lies between red and yellow in hue: a template over cos and sin of
// the hue alone is too wide a bump to tell it from both.
TEST(WhatModelTest, TellsBrownFromRedAndYellow) {
  int right = 0, total = 0;
  ForEachHeldOutCrop(20, [](uint64_t seed) { return View{18.0 * seed, 50}; }, [&](const Object& o, const Eigen::VectorXf& f) {
    const std::string colour(Name(o.color));
    if (colour != "brown" && colour != "red" && colour != "yellow") return;
    bool all = true;
    for (const char* word : {"brown", "red", "yellow"})
      all = all && (TestWhatModel().WordProbability(word, f).value() > 0.5) == (colour == word);
    right += all;
    ++total;
  });
  EXPECT_GE(total, 40);
  EXPECT_GE(right, total * 95 / 100) << right << " of " << total;
}

TEST(WhatModelTest, AnEmptyBoxIsNoObjectAndAPhraseIsAProduct) {
  const Scene scene = GenerateScene(GeneratorOptions{}, 77).value();
  FeatureMap map;
  FuseRendered(scene, {0, 40}, map);
  const Box empty{{3.7, 3.7, 0.35}, {0.35, 0.35, 0.35}, 0};
  const Eigen::VectorXf f = CropFeatures(map, empty);
  EXPECT_LT(TestWhatModel().WordProbability("object", f).value(), 0.5);
  const Eigen::VectorXf g = CropFeatures(map, scene.object(0).box);
  Attributes phrase;
  phrase.color = Name(scene.object(0).color);
  phrase.shape = Name(scene.object(0).shape);
  const WhatModel& m = TestWhatModel();
  EXPECT_NEAR(m.Score(phrase, g).value(), m.WordProbability("object", g).value() *
                                              m.WordProbability(phrase.color, g).value() *
                                              m.WordProbability(phrase.shape, g).value(), 1e-9);
  EXPECT_EQ(m.WordProbability("bowl", g).status().message(),
            "the what detector has no template for \"bowl\" (its training data had none)");
  const WhatModel back = WhatModel::FromJson(m.ToJson(), "what.json").value();
  EXPECT_NEAR(back.Score(phrase, g).value(), m.Score(phrase, g).value(), 1e-5);
  EXPECT_FALSE(WhatModel::FromJson(R"({"format":"els-what","mean":[1]})", "what.json").ok());
}

// A material that two colour statistics tell only together (metal where
// they have the same sign): no linear template can, the units can.
TEST(WhatModelTest, UnitsLearnWhatNoTemplateCan) {
  Rng rng(5);
  const int spread = kCropCellFeatures + 11, highlights = kCropCellFeatures + 12;
  auto example = [&](bool object) {
    WhatExample e{Eigen::VectorXf::Zero(kCropFeatures), {}};
    e.features[0] = object;
    if (!object) return e;
    e.features[spread] = static_cast<float>(rng.Uniform(-1, 1));
    e.features[highlights] = static_cast<float>(rng.Uniform(-1, 1));
    e.words = {e.features[spread] * e.features[highlights] > 0 ? "metal" : "rubber"};
    return e;
  };
  std::vector<WhatExample> train;
  for (int i = 0; i < 1000; ++i) train.push_back(example(i % 5 != 0));
  const WhatModel model = WhatModel::Train(train, WhatTrainingOptions{}).value();
  int right = 0;
  for (int i = 0; i < 400; ++i) {
    const WhatExample e = example(true);
    right += (model.WordProbability("metal", e.features).value() > 0.5) == (e.words[0] == "metal");
  }
  EXPECT_GE(right, 360) << "of 400";
}

TEST(ImageCropFeaturesTest, ForegroundAndItsHue) {
  ImageRgb8 image(40, 40, 3, 120);  // a grey floor
  for (int v = 10; v < 30; ++v)
    for (int u = 15; u < 25; ++u) image.at(u, v, 0) = 200, image.at(u, v, 1) = 30, image.at(u, v, 2) = 30;
  const Box rect{{20, 20, 0}, {10, 15, 0}, 0};  // the red patch, with grey around it
  const Eigen::VectorXf f = ImageCropFeatures(image, rect);
  float foreground = 0;
  for (int i = 0; i < 256; ++i) foreground += f[i];
  EXPECT_NEAR(foreground / 256, 200.0 / 600.0, 0.05);  // 10x20 red pixels of about 20x30
  EXPECT_NEAR(f[1024 + 2], 1.0, 1e-3);  // cos(hue) of red
  EXPECT_NEAR(f[1024 + 3], 0.0, 1e-3);  // sin(hue)
  EXPECT_NEAR(f[kCropFeatures - 2], 30.0 / 40, 1e-6);  // the rectangle's height in the image
}

// The 2D baseline (the shipped 2D D_A) grounds an attribute phrase among
// image rectangles.

}  // namespace
}  // namespace els
