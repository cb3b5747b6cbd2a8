#include "vision/grounding.h"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "lang/base/file.h"
#include "lang/parser.h"
#include "vision/renderer.h"
#include "vision/refexps.h"
#include "vision/snapshot.h"
#include "tests/world/test_models.h"
#include "world/generator.h"
#include "world/relations.h"

namespace els {
namespace {

Renderer& TheRenderer() {
  static std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  return *renderer;
}

void Fuse(const Scene& scene, const View& view, FeatureMap& map, std::vector<int>* visible = nullptr) {
  const Framing framing = FrameScene(scene, 4.0 / 3);
  Frame frame;
  ASSERT_TRUE(TheRenderer().Render(scene, CameraForView(view, framing.target, framing.distance_m, 160, 120), frame).ok());
  ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  if (visible == nullptr) return;
  std::vector<int> pixels(scene.size() + 1, 0);
  for (uint8_t id : frame.mask.pixels) ++pixels[id];
  for (size_t i = 0; i < scene.size(); ++i)
    if (pixels[i + 1] >= 30) visible->push_back(static_cast<int>(i));
}

// D_A trained on views of 30 generated scenes (two views each).
const WhatModel& TestWhatModel() {
  static const WhatModel model = [] {
    std::vector<WhatExample> examples;
    Rng rng(3);
    for (uint64_t seed = 0; seed < 30; ++seed) {
      const Scene scene = GenerateScene(GeneratorOptions{}, 500 + seed).value();
      for (const View& view : {View{30.0 * seed, 20}, View{30.0 * seed + 120, 40}}) {
        FeatureMap map;
        std::vector<int> visible;
        Fuse(scene, view, map, &visible);
        AddViewExamples(scene, visible, map, rng, examples);
      }
    }
    return WhatModel::Train(examples, WhatTrainingOptions{}).value();
  }();
  return model;
}

// Each visible object of `scenes` held-out generated scenes, scene s seen
// from view(s), with its crop's features.
void ForEachHeldOutCrop(int scenes, const std::function<View(uint64_t)>& view,
                        const std::function<void(const Object&, const Eigen::VectorXf&)>& visit) {
  for (uint64_t seed = 0; seed < static_cast<uint64_t>(scenes); ++seed) {
    const Scene scene = GenerateScene(GeneratorOptions{}, 900 + seed).value();
    FeatureMap map;
    std::vector<int> visible;
    Fuse(scene, view(seed), map, &visible);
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
  Fuse(scene, {0, 40}, map);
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
  Fuse(scene, {0, 40}, map);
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
  Fuse(scene, {0, 40}, map);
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
TEST(RefexpsTest, EachNamesExactlyItsTarget) {
  int relational = 0, total = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const Scene scene = GenerateScene(GeneratorOptions{}, 300 + seed).value();
    std::vector<int> all;
    for (size_t i = 0; i < scene.size(); ++i) all.push_back(static_cast<int>(i));
    for (const Refexp& r : MakeRefexps(scene, all)) {
      const DependencyTree tree = ParseUtterance(r.text).value();
      ASSERT_EQ(tree.kind, UtteranceKind::kReferringExpression) << r.text;
      auto fits = [&](int object, const Object& o) {
        const Attributes& a = tree.objects[object].attributes;
        return (a.shape.empty() || a.shape == Name(o.shape)) && (a.color.empty() || a.color == Name(o.color)) &&
               (a.size.empty() || a.size == Name(o.size)) && (a.material.empty() || a.material == Name(o.material));
      };
      int matching = 0, found = -1;
      for (size_t i = 0; i < scene.size(); ++i) {
        bool ok = fits(0, scene.object(i));
        for (const Relation& rel : tree.relations) {
          bool some = false;
          for (size_t j = 0; j < scene.size(); ++j)
            some |= j != i && fits(1, scene.object(j)) && Holds(rel.name, scene.object(i), scene.object(j));
          ok &= some;
        }
        if (ok) ++matching, found = static_cast<int>(i);
      }
      EXPECT_EQ(matching, 1) << r.text;
      EXPECT_EQ(found, r.target) << r.text;
      // A relational one names its anchor: the one object its second phrase fits.
      EXPECT_EQ(r.anchor >= 0, r.relational) << r.text;
      if (r.relational) {
        int anchors = 0;
        for (size_t j = 0; j < scene.size(); ++j) anchors += fits(1, scene.object(j));
        EXPECT_EQ(anchors, 1) << r.text;
        EXPECT_TRUE(fits(1, scene.object(r.anchor))) << r.text;
        EXPECT_TRUE(Holds(tree.relations[0].name, scene.object(r.target), scene.object(r.anchor))) << r.text;
      }
      relational += r.relational;
      ++total;
    }
  }
  EXPECT_GT(relational, total / 4);
}

}  // namespace
}  // namespace els
