// The what generator G_A of the paper, the what detector's stochastic
// counterpart: a noun phrase and noise -> the crop features (vision/
// what_model.h) an object of that phrase shows, its appearance.
//
// The features split into the parts each kind of word decides: the cells
// (shapes), hue, saturation and value (colours), the other colour
// statistics (materials) and the size (sizes). For every word G_A keeps a
// Gaussian over its part, fitted to the training crops of objects with that
// word (with a full covariance, except over a shape's many cells: there a
// diagonal one), and how often the word was seen. A phrase's appearance
// takes each part from its stated word, or from a word of that kind drawn by
// how often it was seen, plus Gaussian noise: so combinations never seen in
// training can be drawn. Distance() compares two appearances over the parts
// a phrase states, each part's root-mean-square difference in units of the
// features' spread, averaged over the parts (so a colour word counts as much
// as a shape's many cells). Thread-safe for reads.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "vision/what_model.h"
#include "world/random.h"

namespace els {

class WhatGenerator {
 public:
  /// From the crops of objects (examples with words; empty boxes are skipped).
  static StatusOr<WhatGenerator> Train(std::span<const WhatExample> examples);

  /// An appearance for `phrase`; FailedPrecondition for a word never seen.
  StatusOr<Eigen::VectorXf> Sample(const Attributes& phrase, Rng& rng) const;
  /// The mean over the parts `phrase` states (every part for a bare
  /// "object") of their root-mean-square standardised difference.
  double Distance(const Attributes& phrase, const Eigen::VectorXf& a, const Eigen::VectorXf& b) const;

  std::string ToJson() const;
  static StatusOr<WhatGenerator> FromJson(std::string_view text, const std::string& source);

 private:
  struct Word {
    std::string name;
    int part = 0;  // 0 shape, 1 colour, 2 material, 3 size
    int count = 0;
    Eigen::VectorXf mean, stddev;  // over the part's features
    Eigen::MatrixXf factor;        // lower Cholesky factor of the covariance; empty: diagonal
  };
  const Word* Find(const std::string& name) const;

  std::vector<Word> words_;
  Eigen::VectorXf spread_;  // every feature's standard deviation over all objects
};

}  // namespace els
