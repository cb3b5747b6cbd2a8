// Referential grounding: which boxes a referring expression's noun phrases
// denote (the paper's 3D referential detection).
//
// Every noun phrase gets a unary score per candidate box from the what
// detector D_A; scores under `min_unary` rule the pair out. Every stated
// relation gets a pairwise score from the where classifier D_S; one under
// `min_pairwise` (the relation does not hold) rules the assignment out. All
// assignments of phrases to distinct boxes are searched; the best product of
// unary and pairwise scores wins. When the runner-up puts the referent in
// another box with a score within `tie_ratio` of the best, the grounding is
// ambiguous and says so instead of guessing. Spatial words are read in the
// world's reference frame, or as seen from `view` (directions projected on
// the ground) when one is given. Deterministic; thread-safe.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "vision/what_model.h"
#include "world/box.h"
#include "world/where_model.h"

namespace els {

/// What grounding chooses among: the map's proposals, or the scene's true boxes.
enum class Candidates { kProposals, kTrueBoxes };

struct GroundingOptions {
  double min_unary = 0.4;
  double min_pairwise = 0.5;
  double tie_ratio = 0.9;
  std::optional<Camera> view;  // read spatial words as seen from this camera
};

struct Assignment {
  std::vector<int> boxes;        // per tree object, a candidate index
  std::vector<double> unary;     // per tree object
  std::vector<double> pairwise;  // per tree relation
  double score = 0;
};

struct Grounding {
  int referent = -1;                // tree object of the referent
  /// The best assignment for each box the referent could be, best first
  /// (at most 5); empty if nothing fits.
  std::vector<Assignment> ranked;
  bool ambiguous = false;           // ranked[1] puts the referent elsewhere, nearly as well
};

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates, const FeatureMap& map,
                           const WhatModel& what, const WhereModel& where, const GroundingOptions& options);

/// The same with the candidates' D_A features given: the 2D baseline grounds
/// image rectangles (their image-crop features, a 2D D_S over them).
StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates,
                           const std::vector<Eigen::VectorXf>& features, const WhatModel& what, const WhereModel& where,
                           const GroundingOptions& options);

/// The 2D baseline (after Hu et al.'s modular network, as in the paper): the
/// candidates' rectangles in `camera`'s image (`rects`, pixels), scored by a
/// 2D D_A on image crops of `rgb` and a 2D D_S on the rectangles in the flat
/// boxes' units (vision/flat_space.h).
StatusOr<Grounding> GroundInImage(const DependencyTree& tree, const std::vector<Box>& candidates, const Camera& camera,
                                  const ImageRgb8& rgb, const WhatModel& what, const WhereModel& where,
                                  std::vector<Box>& rects);

/// The boxes turned about z so that `camera`'s view direction, projected on
/// the ground, becomes +y (the reference viewer's): words "as seen".
Box AsSeenFrom(const Box& box, const Camera& camera);

}  // namespace els
