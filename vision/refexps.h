// Referring expressions made from a true scene, for evaluating grounding:
// each names exactly one object, by the relation rule (world/relations.h),
// among the objects a view shows; and questions with their true answers,
// for evaluating answering (MakeQuestions, TrueAnswer, at the end).
//
// MakeRefexps gives the paper's two kinds for each visible target: the
// shortest attribute phrase that only it fits ("the red cube"), and a
// relational one ("the cube left of the gray sphere") whose head phrase fits
// several objects but whose relation to a uniquely described visible anchor
// singles the target out.
//
// MakeFamilyRefexps gives CLEVR-Ref+'s seven families in els's own words,
// with their phrasings varied (relative clauses, "(s)", topics with "it",
// "on the left side of", ...): zero_hop (an ordinal: "the second one of the
// cube(s) from left"), one_hop, two_hop and three_hop (chains of relations
// to an anchor), same_relate ("any other things of the same color as the
// cube"), single_and (two relations) and single_or ("the spheres that are
// either the red thing or the second cube from the right"). Each is kept
// only if TrueReferents gives exactly its target, and an ordinal only where
// its neighbours along the side are at least kOrdinalGapM away.
// Directions are the world's. Deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/question.h"
#include "world/scene.h"

namespace els {

struct Refexp {
  std::string text;
  int target = -1;      // scene object
  bool relational = false;
  int anchor = -1;      // a relational one's anchor (scene object)
  std::string family;   // "attributes", "relations", or a CLEVR-Ref+ family
  bool operator==(const Refexp&) const = default;
};

std::vector<Refexp> MakeRefexps(const Scene& scene, const std::vector<int>& visible);

inline constexpr double kOrdinalGapM = 0.3;

/// Up to `per_family` expressions of each family per scene view, targets
/// drawn by `seed`.
std::vector<Refexp> MakeFamilyRefexps(const Scene& scene, const std::vector<int>& visible, uint64_t seed,
                                      int per_family = 2);

/// The family names, in order.
const std::vector<std::string>& RefexpFamilies();

/// What a referring expression's referent denotes among the `domain`
/// objects of `scene` by the relation rule and the true attributes (an
/// "it" from before the utterance denotes nothing); world directions.
std::vector<int> TrueReferents(const DependencyTree& tree, const Scene& scene, const std::vector<int>& domain);

/// A question made from a true scene, with its true answer.
struct MadeQuestion {
  std::string text, family, answer;
  bool operator==(const MadeQuestion&) const = default;
};

/// CLEVR's nine question families, in order: zero_hop, one_hop, two_hop,
/// three_hop, single_and, single_or, same_relate, comparison, compare_integer.
const std::vector<std::string>& QuestionFamilies();

/// Up to `per_family` questions of each family about the `visible` objects,
/// drawn by `seed`, phrased as CLEVR's generator and people write them; each
/// kept only if it parses and TrueAnswer has an answer.
std::vector<MadeQuestion> MakeQuestions(const Scene& scene, const std::vector<int>& visible, uint64_t seed,
                                        int per_family = 3);

/// The answer the scene gives among the `domain` objects, by TrueReferents;
/// "" when a phrase that names one object (NamesOne) does not name exactly
/// one, or an ordinal's neighbours are closer than kOrdinalGapM.
std::string TrueAnswer(const Question& question, const Scene& scene, const std::vector<int>& domain);

}  // namespace els
