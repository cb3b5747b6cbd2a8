// The learned "where" modules of the paper, trained from example pairs.
//
//  - D_S, the where classifier: two boxes and a relation -> the probability
//    that the relation holds. One small network per relation (offset and
//    both boxes' half-extents -> 16 tanh units -> sigmoid), trained by
//    full-batch Adam on cross-entropy.
//  - G_S, the where generator: a relation (and noise) -> an offset from the
//    object's centre to the subject's. A Gaussian mixture per relation
//    (diagonal covariances, fitted by EM) over the offsets seen in training:
//    it samples the distribution of the data, not a hand-made rule.
// Relations without enough examples of both kinds are not learned (Knows()
// says so). A converse ("under", lang/lexicon.h's LearnedRelation) is
// answered by the relation it turns round. Training is seeded and
// deterministic. Thread-safe for reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang/base/status.h"
#include "world/box.h"
#include "world/random.h"
#include "world/scene.h"

namespace els {

/// One ordered pair of a training scene and the relations that hold for it
/// (bit r for RelationNames()[r]).
struct WhereExample {
  Box subject, object;
  uint32_t holds = 0;
};

struct WhereTrainingOptions {
  int epochs = 300;
  double learning_rate = 0.02;
  int components = 4;           // Gaussians per relation in G_S
  int min_examples = 50;        // of each kind, to learn a relation
  size_t max_examples = 20000;  // a seeded subset beyond this
  uint64_t seed = 0;
};

class WhereModel {
 public:
  static StatusOr<WhereModel> Train(std::span<const WhereExample> examples, const WhereTrainingOptions& options);

  bool Knows(std::string_view relation) const;
  /// D_S: probability that `relation` holds from `subject` to `object`.
  StatusOr<double> Probability(std::string_view relation, const Box& subject, const Box& object) const;
  /// G_S: an offset subject.center - object.center drawn for `relation`.
  StatusOr<Eigen::Vector3d> SampleOffset(std::string_view relation, Rng& rng) const;

  /// D_S where it learned: within kTrustedOffsetM along x and y (the
  /// largest offset of two objects on CLEVR's table). Beyond, where the
  /// networks extrapolate, the relation rule's 1 or 0 (world/relations.h):
  /// at such distances a direction is plain to see.
  StatusOr<double> TrustedProbability(std::string_view relation, const Box& subject, const Box& object) const;
  static constexpr double kTrustedOffsetM = 6.0;

  std::string ToJson() const;
  static StatusOr<WhereModel> FromJson(std::string_view text, const std::string& source);

 private:
  struct Classifier {
    Eigen::Matrix<double, 16, 9> w1;
    Eigen::Matrix<double, 16, 1> b1, w2;
    double b2 = 0;
  };
  struct Mixture {
    std::vector<double> weights;
    std::vector<Eigen::Vector3d> means, sigmas;  // diagonal standard deviations
  };
  struct Learned {
    Classifier classifier;
    Mixture mixture;
  };
  const Learned* Find(std::string_view relation) const;

  std::vector<std::optional<Learned>> relations_;  // by RelationNames() index
};

/// The examples of every ordered pair of objects of `scene`, labelled by the
/// relation rule (world/relations.h).
std::vector<WhereExample> PairExamples(const Scene& scene);

}  // namespace els
