// The what detector D_A of the paper: a noun phrase and a 3D box in the
// feature map -> the probability that the box holds such an object.
//
// The box's crop of the map is resampled to 8x8x8 cells in the box's own
// frame (the shares of 3x3x3 samples in each cell that are occupied and seen
// free), plus colour statistics of its occupied voxels (hue, saturation and
// value of their mean colour, the hue's second and third harmonics weighed by
// the saturation, brightness spread, highlights, glints) and its size (its
// largest half-extent: a bowl is as large as it is wide, not as tall). Each
// word has a linear template over its own standardised features (hue, its
// harmonics, saturation and value for colours, all colour statistics for
// materials, cells and size for shapes and "object", size for sizes); the
// materials also share a learned layer of 32 ReLU units over the colour
// statistics, which their templates weigh too: sigmoid(<template, features>
// + <unit template, units> + bias). All are trained together by logistic
// regression on crops (AddViewExamples: true boxes, proposals, empty random
// boxes): "object" tells objects from empty ones; each attribute word
// (colours, shapes, sizes, materials) tells, among objects, those with it from
// the others, p(word | object). A
// noun phrase scores p(object) times the product of its words'
// probabilities, so combinations never seen in training work.
// Thread-safe for reads.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "world/box.h"
#include "world/random.h"
#include "world/scene.h"

namespace els {

inline constexpr int kCropCells = 8;
inline constexpr int kCropSamples = 3;  // per cell and axis
// The layout of crop features: occupied then seen-free per cell, colour
// statistics (hue, saturation, value and the hue's harmonics first), size
// (the largest half-extent, squared).
inline constexpr int kCropCellFeatures = 2 * kCropCells * kCropCells * kCropCells;
inline constexpr int kCropColourFeatures = 16;
inline constexpr int kCropHueFeatures = 10;
inline constexpr int kCropFeatures = kCropCellFeatures + kCropColourFeatures + 2;

/// The features of `box`'s crop of `map`. Of a map of "load rgb" views
/// alone, a cell inside a lifted shape counts as occupied.
Eigen::VectorXf CropFeatures(const FeatureMap& map, const Box& box);

/// Paints crop features (an appearance G_A drew) into the voxels of `box`
/// in `map`, so that CropFeatures reads them back: each voxel takes its
/// cell's likeliest state (occupied, seen free or unknown, as one
/// measurement), an occupied one the mean colour's hue, saturation and
/// value, lightened (no further than white) and darkened in a checkerboard
/// to the brightness spread. Highlights and glints are not painted.
void PaintCrop(const Eigen::VectorXf& features, const Box& box, FeatureMap& map);

/// The 2D baseline's features of an image rectangle (a flat box in pixels,
/// see ImageRect), in the same layout: a 16x16 grid of foreground (pixels
/// unlike the rectangle's border) and brightness in the cells' first half,
/// the colour statistics of the foreground pixels, the rectangle's height
/// as a fraction of the image's.
Eigen::VectorXf ImageCropFeatures(const ImageRgb8& image, const Box& rect);

struct WhatExample {
  Eigen::VectorXf features;
  std::vector<std::string> words;  // the attribute words that hold; empty for an empty box
};

/// The training crops of one view fused into `map`: every visible object
/// of `scene` at its true box; every proposal, as the object it overlaps by
/// a 3D IoU of 0.5 or more, as no object if it overlaps none by 0.25 (in
/// between it is left out: neither); and two empty random boxes.
void AddViewExamples(const Scene& scene, const std::vector<int>& visible, const FeatureMap& map, Rng& rng,
                     std::vector<WhatExample>& out);

/// The same for the 2D baseline: image crops of `rgb` at the true boxes'
/// rectangles, at the proposals' rectangles (matched by a 2D IoU of 0.5 or
/// more, left out from 0.25) and at two empty random rectangles.
void AddImageExamples(const Scene& scene, const std::vector<int>& visible, const FeatureMap& map, const ImageRgb8& rgb,
                      const Camera& camera, Rng& rng, std::vector<WhatExample>& out);

struct WhatTrainingOptions {
  int epochs = 600;
  double learning_rate = 0.01;
  double l2 = 1e-3;
  uint64_t seed = 0;  // the units' first weights
};

class WhatModel {
 public:
  static StatusOr<WhatModel> Train(std::span<const WhatExample> examples, const WhatTrainingOptions& options);

  /// The words it has a template for ("red", "cube", ..., "object").
  std::vector<std::string> Words() const;
  /// p(word | box), or an error for a word without a template.
  StatusOr<double> WordProbability(std::string_view word, const Eigen::VectorXf& features) const;
  /// p(object) times p(word | object) for each stated attribute.
  StatusOr<double> Score(const Attributes& phrase, const Eigen::VectorXf& features) const;

  std::string ToJson() const;
  static StatusOr<WhatModel> FromJson(std::string_view text, const std::string& source);

 private:
  StatusOr<size_t> WordIndex(std::string_view word) const;
  // p(word w | standardised features x); `outputs` caches each unit layer's.
  double Probability(size_t w, const Eigen::VectorXf& x, std::vector<Eigen::VectorXf>& outputs) const;

  // A layer of ReLU units over some standardised features, shared by a kind of word.
  struct Units {
    std::vector<int> inputs;   // feature indices
    Eigen::MatrixXf weights;   // units x inputs
    Eigen::VectorXf bias;      // units
  };
  Eigen::VectorXf mean_, scale_;
  std::vector<Units> units_;
  std::vector<std::string> words_;
  std::vector<Eigen::VectorXf> templates_;
  std::vector<int> unit_layer_;  // per word: its index in units_, or -1
  std::vector<Eigen::VectorXf> unit_templates_;
  std::vector<float> biases_;
};

}  // namespace els
