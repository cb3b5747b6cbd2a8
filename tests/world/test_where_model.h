// A where model trained once per test binary on generated scenes.
#pragma once

#include "world/generator.h"
#include "world/where_model.h"

namespace els {

inline const WhereModel& TestWhereModel() {
  static const WhereModel model = [] {
    std::vector<WhereExample> examples;
    for (uint64_t seed = 0; seed < 40; ++seed) {
      GeneratorOptions options;
      options.num_objects = 6;
      const std::vector<WhereExample> pairs = PairExamples(GenerateScene(options, seed).value());
      examples.insert(examples.end(), pairs.begin(), pairs.end());
    }
    WhereTrainingOptions training;
    training.max_examples = 2000;
    return WhereModel::Train(examples, training).value();
  }();
  return model;
}

}  // namespace els
