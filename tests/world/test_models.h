// Where and size models trained once per test binary on generated scenes.
#pragma once

#include "world/generator.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {

inline const std::vector<Scene>& TestScenes() {
  static const std::vector<Scene> scenes = [] {
    std::vector<Scene> generated;
    for (uint64_t seed = 0; seed < 40; ++seed) {
      GeneratorOptions options;
      options.num_objects = 6;
      generated.push_back(GenerateScene(options, seed).value());
    }
    return generated;
  }();
  return scenes;
}

inline const WhereModel& TestWhereModel() {
  static const WhereModel model = [] {
    std::vector<WhereExample> examples;
    for (const Scene& scene : TestScenes()) {
      const std::vector<WhereExample> pairs = PairExamples(scene);
      examples.insert(examples.end(), pairs.begin(), pairs.end());
    }
    WhereTrainingOptions training;
    training.max_examples = 2000;
    return WhereModel::Train(examples, training).value();
  }();
  return model;
}

inline const SizeModel& TestSizeModel() {
  static const SizeModel model = [] {
    std::vector<SizeExample> examples;
    for (const Scene& scene : TestScenes()) {
      const std::vector<SizeExample> some = SizeExamples(scene);
      examples.insert(examples.end(), some.begin(), some.end());
    }
    return SizeModel::Train(examples).value();
  }();
  return model;
}

}  // namespace els
