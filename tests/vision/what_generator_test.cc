#include "vision/what_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lang/base/file.h"

namespace els {
namespace {

struct Shipped {
  WhatModel what = WhatModel::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/what.json").value(), "what.json")
                       .value();
  WhatGenerator generator =
      WhatGenerator::FromJson(ReadFile(std::string(ELS_SOURCE_DIR) + "/models/what_generator.json").value(),
                              "what_generator.json")
          .value();
};

Attributes Phrase(std::string shape, std::string color, std::string size = "", std::string material = "") {
  Attributes a;
  a.shape = std::move(shape);
  a.color = std::move(color);
  a.size = std::move(size);
  a.material = std::move(material);
  return a;
}

// What G_A draws for a phrase, D_A reads as that phrase: each stated word
// above 0.5 for at least 43 of 50 draws (and a colour not stated stays
// below it), also for combinations CLEVR's training data may never pair.
// (D_A itself tells yellow from brown in 0.96 of held-out crops, under
// random render styles; no draw can be read better than the real thing.)
TEST(WhatGeneratorTest, DrawsOfAPhraseReadAsThatPhraseToD_A) {
  const Shipped m;
  Rng rng(3);
  for (const Attributes& phrase : {Phrase("cube", "red"), Phrase("sphere", "blue", "large"),
                                   Phrase("cylinder", "purple", "small"), Phrase("bowl", "green"),
                                   Phrase("cube", "yellow", "", "metal")}) {
    int right = 0, wrong_colour = 0;
    const std::string other = phrase.color == "blue" ? "red" : "blue";
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXf f = m.generator.Sample(phrase, rng).value();
      bool all = true;
      for (const std::string* w : {&phrase.shape, &phrase.color, &phrase.size})
        if (!w->empty()) all = all && m.what.WordProbability(*w, f).value() > 0.5;
      right += all;
      wrong_colour += m.what.WordProbability(other, f).value() > 0.5;
    }
    EXPECT_GE(right, 43) << phrase.Describe();
    EXPECT_LE(wrong_colour, 5) << phrase.Describe();
  }
}

// Painted into a map at a box as tall as it drew, a draw crops back to what
// D_A reads as the phrase (43 of 50, and within 2 of as often as the draw
// itself), to cells mostly occupied where the likeliest state it drew is
// occupied (but at cells' edges, where a voxel straddles two cells) and to
// the hue, saturation and value it drew.
TEST(WhatGeneratorTest, PaintedDrawsCropBackToThePhrase) {
  const Shipped m;
  Rng rng(3);
  MapGrid grid;
  grid.min_corner = {-1, -1, 0};
  grid.nx = grid.ny = 40;
  grid.nz = 32;
  FeatureMap map(grid);
  constexpr int kCells = kCropCellFeatures / 2, kColour = kCropCellFeatures;
  for (const Attributes& phrase : {Phrase("cube", "red"), Phrase("sphere", "blue", "large"),
                                   Phrase("cylinder", "purple", "small"), Phrase("bowl", "green"),
                                   Phrase("cube", "yellow", "", "metal")}) {
    int painted = 0, drawn = 0, cells_differ = 0;
    double colour_error = 0;
    auto reads = [&](const Eigen::VectorXf& f) {
      bool all = true;
      for (const std::string* w : {&phrase.shape, &phrase.color, &phrase.size})
        if (!w->empty()) all = all && m.what.WordProbability(*w, f).value() > 0.5;
      return all;
    };
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXf f = m.generator.Sample(phrase, rng).value();
      const double h = std::clamp<double>(f[kCropFeatures - 2], 0.2, 0.9);
      const Box box{{0.1, -0.05, h}, {h, h, h}, 0.3};
      map.Clear();
      PaintCrop(f, box, map);
      const Eigen::VectorXf back = CropFeatures(map, box);
      painted += reads(back);
      drawn += reads(f);
      for (int c = 0; c < kCells; ++c) {
        const float occupied = f[c], free = f[kCells + c], unknown = 1 - occupied - free;
        const bool is_occupied = occupied >= free && occupied >= unknown;
        cells_differ += (back[c] > 0.5f) != is_occupied;
      }
      const double hue = std::remainder(std::atan2(back[kColour + 3], back[kColour + 2]) -
                                            std::atan2(f[kColour + 3], f[kColour + 2]), 2 * M_PI);
      for (double e : {hue, static_cast<double>(back[kColour + 4] - std::clamp(f[kColour + 4], 0.0f, 1.0f)),
                       static_cast<double>(back[kColour + 5] - std::clamp(f[kColour + 5], 0.0f, 1.0f))})
        colour_error = std::max(colour_error, std::abs(e));
    }
    EXPECT_GE(painted, 43) << phrase.Describe();
    EXPECT_GE(painted, drawn - 2) << phrase.Describe();
    EXPECT_LT(cells_differ, 50 * kCells / 20) << phrase.Describe();
    EXPECT_LT(colour_error, 0.05) << phrase.Describe();
  }
}

TEST(WhatGeneratorTest, DistanceTellsTheSamePhraseFromAnother) {
  const Shipped m;
  Rng rng(5);
  const Attributes red_cube = Phrase("cube", "red"), blue_sphere = Phrase("sphere", "blue");
  double same = 0, different = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXf a = m.generator.Sample(red_cube, rng).value();
    same += m.generator.Distance(red_cube, a, m.generator.Sample(red_cube, rng).value());
    different += m.generator.Distance(red_cube, a, m.generator.Sample(blue_sphere, rng).value());
    EXPECT_EQ(m.generator.Distance(red_cube, a, a), 0);
  }
  EXPECT_LT(same, 0.7 * different);
}

TEST(WhatGeneratorTest, UnknownWordsAndBadFilesAreRefused) {
  const Shipped m;
  Rng rng(1);
  EXPECT_EQ(m.generator.Sample(Phrase("cube", "pink"), rng).status().code(), StatusCode::kFailedPrecondition);
  StatusOr<WhatGenerator> back = WhatGenerator::FromJson(m.generator.ToJson(), "again");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->ToJson(), m.generator.ToJson());
  EXPECT_FALSE(WhatGenerator::FromJson("{\"format\": \"els-what\"}", "x.json").ok());
}

}  // namespace
}  // namespace els
