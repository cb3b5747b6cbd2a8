// Referential grounding: which boxes a referring expression's noun phrases
// denote (the paper's 3D referential detection).
//
// A noun phrase denotes a set of candidate boxes, each with a score. The
// what detector D_A gives every candidate a unary score for the phrase's
// attributes; under `min_unary` (`min_member` for a plural, a number or an
// ordinal: a set's members must be more likely than not) it is not a
// member. Each modifier then keeps the members that it relates to some
// member of its own phrase: a spatial relation by the where classifier D_S
// (at least `min_pairwise`), "is" by being that member, "of the same colour
// as" by the probability that D_A reads the same colour for both. Modifiers
// joined by "or" are a union, others an intersection; a member's score is its
// unary score times, for each modifier, the best product of D_S and the
// anchor's score. An ordinal then picks one member, counted along the reading
// frame: across the view (left, right) or by depth (front, behind) from the
// camera `view`, else along the world's x and y. A pronoun denotes what its
// antecedent does, or `discourse` when the antecedent came before the
// utterance. A singular referent is the best member, ambiguous when the
// runner-up's score is within `tie_ratio` of it; a plural one is every
// member. Spatial words are read in the world's reference frame, or as seen
// from `view` (directions projected on the ground). Deterministic; thread-safe.
#pragma once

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
  double min_member = 0.5;
  double min_pairwise = 0.5;
  double tie_ratio = 0.9;
  std::optional<Camera> view;   // read spatial words (and count ordinals) as seen from this camera
  std::vector<int> discourse;   // the candidates an "it" from before the utterance names
  /// A question's reading: every phrase but the referent that names one
  /// object (NamesOne) keeps only its best member. Such a phrase (and a
  /// referent that names one) is presupposed: when nothing fits it at D_A's
  /// threshold, it is read again at `min_presupposed`.
  bool unique_anchors = false;
  double min_presupposed = 0.1;
  /// The referent read as a set (members at `min_member`), as counting and
  /// "is there" ask.
  bool referent_as_set = false;
};

struct Assignment {
  std::vector<int> boxes;        // per tree object, a candidate index; -1 when the reading does not use it
  std::vector<double> unary;     // per tree object (0 when unused)
  std::vector<double> pairwise;  // per tree relation (0 when unused: the goal, an "or" not taken)
  double score = 0;
};

struct Grounding {
  int referent = -1;                // tree object of the referent
  /// The best assignment for each box the referent could be, best first
  /// (at most 5); empty if nothing fits.
  std::vector<Assignment> ranked;
  bool ambiguous = false;           // singular, and ranked[1] puts the referent elsewhere, nearly as well
  bool plural = false;              // the referent phrase asks for a set: `members` is the answer
  std::vector<int> members;         // every candidate the referent denotes, best first
  /// Why nothing fits when the reason is not a low score: "there are 3 cube(s)
  /// from the left, not a ninth", "2 fit \"both cubes\"".
  std::string problem;
  /// With unique_anchors, per mention: the one candidate a phrase that names
  /// one object keeps (the referent's best), its score, whether it was found
  /// only below D_A's threshold, and a rival nearly as good; -1 when none
  /// fits (a false premise) or the phrase is not such.
  struct Kept {
    int candidate = -1;
    double score = 0;
    bool presupposed = false;
    int rival = -1;  // another candidate within tie_ratio of its score, or -1
  };
  std::vector<Kept> unique;
};

/// The one candidate a grounding names: a singular referent's best when it
/// is not ambiguous, a plural one's only member; -1 otherwise.
int NamedCandidate(const Grounding& grounding);

/// What grounding reads of each candidate: the box D_S compares and the D_A
/// features. In 3D the box itself and its crop of the map; for the 2D
/// baseline its rectangle in the image (`rects`, pixels) as a flat box
/// (vision/flat_space.h) and the image crop's features.
struct CandidateReadings {
  std::vector<Box> boxes, rects;
  std::vector<Eigen::VectorXf> features;
};
CandidateReadings ReadInMap(const std::vector<Box>& candidates, const FeatureMap& map);
StatusOr<CandidateReadings> ReadInImage(const std::vector<Box>& candidates, const Camera& camera, const ImageRgb8& rgb);

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates, const FeatureMap& map,
                           const WhatModel& what, const WhereModel& where, const GroundingOptions& options);

/// The same with the candidates' D_A features given (the tree may also be an
/// instruction: its target is the referent, its goal is not grounded): the 2D baseline grounds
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
                                  std::vector<Box>& rects, std::vector<int> discourse = {});

/// For each of `boxes`, the candidate whose centre is nearest on the ground
/// within `within_m`, each once: what the discourse's boxes are now.
std::vector<int> NearestCandidates(const std::vector<Box>& boxes, const std::vector<Box>& candidates,
                                   double within_m = 0.5);

/// The boxes turned about z so that `camera`'s view direction, projected on
/// the ground, becomes +y (the reference viewer's): words "as seen".
Box AsSeenFrom(const Box& box, const Camera& camera);

}  // namespace els
