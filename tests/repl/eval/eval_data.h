// What the harness tests share: the shipped models, and one small dataset
// generated once per test binary (5 scenes, the last two for testing, four
// views each at 160x120).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lang/base/file.h"
#include "tests/temp_path.h"
#include "vision/dataset.h"
#include "vision/what_model.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {

template <typename Model>
Model ReadShippedModel(const std::string& name) {
  const std::string path = std::string(ELS_SOURCE_DIR) + "/models/" + name;
  return Model::FromJson(ReadFile(path).value(), path).value();
}

inline const WhatModel& ShippedWhat() {
  static const WhatModel model = ReadShippedModel<WhatModel>("what.json");
  return model;
}
inline const WhereModel& ShippedWhere() {
  static const WhereModel model = ReadShippedModel<WhereModel>("where.json");
  return model;
}
inline const SizeModel& ShippedSize() {
  static const SizeModel model = ReadShippedModel<SizeModel>("size.json");
  return model;
}

/// The test split's folder of the shared dataset.
inline std::string EvalTestSplit() {
  static const std::string split = [] {
    const std::filesystem::path root = TempPath("eval_data");
    DatasetOptions o;
    o.scenes = 5;
    o.train = 3;
    o.azimuths = 2;
    o.elevations = 2;
    o.elevation_list = {30, 50};
    o.width = 160;
    o.height = 120;
    o.descriptions = 0;
    o.seed = 11;
    EXPECT_TRUE(GenerateDataset(root.string(), o).ok());
    return (root / "test").string();
  }();
  return split;
}

inline std::vector<ViewFiles> EvalTestViews() { return ListViews(EvalTestSplit(), {}, 100).value(); }

}  // namespace els
