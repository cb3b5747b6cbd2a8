#include "vision/compare.h"

#include <gtest/gtest.h>

#include <string>

#include "lang/base/file.h"
#include "vision/proposals.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "vision/what_generator.h"
#include "world/generator.h"
#include "world/intersection.h"

namespace els {
namespace {

const WhatGenerator& ShippedGenerator() {
  static const WhatGenerator generator = [] {
    const std::string path = std::string(ELS_SOURCE_DIR) + "/models/what_generator.json";
    return WhatGenerator::FromJson(ReadFile(path).value(), path).value();
  }();
  return generator;
}

Attributes PhraseOf(const Object& o) {
  return {std::string(Name(o.shape)), std::string(Name(o.color)), std::string(Name(o.size)),
          std::string(Name(o.material))};
}

// A map compared with itself at its scene's true boxes: each object goes to
// the proposal on it, each to a different one.
TEST(CompareTest, AMapMatchesItsOwnObjectsToTheirProposals) {
  GeneratorOptions options;
  options.num_objects = 4;
  const Scene scene = GenerateScene(options, 21).value();
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  const Framing framing = FrameScene(scene, 4.0 / 3);
  FeatureMap map;
  for (double azimuth : {0.0, 90.0, 180.0, 270.0}) {
    Frame frame;
    ASSERT_TRUE(renderer->Render(scene, CameraForView({azimuth, 40}, framing.target, framing.distance_m, 160, 120), frame)
                    .ok());
    ASSERT_TRUE(map.Fuse(frame.rgb, frame.depth, frame.camera).ok());
  }
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  std::vector<ImaginedObject> imagined;
  for (const Object& o : scene.objects()) imagined.push_back({PhraseOf(o), o.box});
  StatusOr<Comparison> c = CompareImagined(map, imagined, map, ShippedGenerator());
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->proposals, proposals.size());
  ASSERT_EQ(c->objects.size(), scene.size());
  EXPECT_EQ(c->matched, static_cast<int>(scene.size()));
  std::vector<int> used;
  for (size_t k = 0; k < scene.size(); ++k) {
    const int j = c->objects[k].proposal;
    ASSERT_GE(j, 0);
    EXPECT_GE(Iou3d(proposals[j].box, scene.object(k).box), 0.5) << "object " << k + 1;
    EXPECT_EQ(std::count(used.begin(), used.end(), j), 0);
    used.push_back(j);
  }
}

TEST(CompareTest, AnEmptyMapHasNothingToCompareWith) {
  const FeatureMap empty;
  const std::vector<ImaginedObject> one{{Attributes{"cube", "red", "", ""}, Box{}}};
  EXPECT_EQ(CompareImagined(empty, one, empty, ShippedGenerator()).status().code(), StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace els
