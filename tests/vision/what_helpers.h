// A D_A trained once per test binary, and generated scenes fused from one
// RGB-D view at 160x120.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "tests/vision/render_helpers.h"
#include "vision/what_model.h"
#include "world/random.h"

namespace els {

// Fuses one view of `scene` into `map`; `visible` gets the objects of 30
// pixels or more.
inline void FuseRendered(const Scene& scene, const View& view, FeatureMap& map, std::vector<int>* visible = nullptr) {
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
inline const WhatModel& TestWhatModel() {
  static const WhatModel model = [] {
    std::vector<WhatExample> examples;
    Rng rng(3);
    for (uint64_t seed = 0; seed < 30; ++seed) {
      const Scene scene = GenerateScene(GeneratorOptions{}, 500 + seed).value();
      for (const View& view : {View{30.0 * seed, 20}, View{30.0 * seed + 120, 40}}) {
        FeatureMap map;
        std::vector<int> visible;
        FuseRendered(scene, view, map, &visible);
        AddViewExamples(scene, visible, map, rng, examples);
      }
    }
    return WhatModel::Train(examples, WhatTrainingOptions{}).value();
  }();
  return model;
}

}  // namespace els
