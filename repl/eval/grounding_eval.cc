#include "repl/eval/grounding_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "lang/parser.h"
#include "vision/detection_eval.h"
#include "vision/flat_space.h"
#include "vision/grounding.h"
#include "vision/refexps.h"
#include "vision/what_model.h"
#include "world/intersection.h"
#include "world/where_model.h"

namespace els {

double GroundingTally::F1() const {
  const double p = Precision(), r = Recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0;
}

GroundingTally GroundingEval::All() const {
  return {attributes.total + relations.total, attributes.answered + relations.answered,
          attributes.right + relations.right};
}

StatusOr<GroundingEval> EvaluateGrounding(const std::vector<ViewFiles>& views, const GroundingEvalOptions& options,
                                          const WhatModel& what, const WhereModel& where, const EvalHooks& hooks) {
  const bool flat = options.space == Space::k2d;
  GroundingEval out;
  out.families.resize(RefexpFamilies().size());
  const GroundingOptions thresholds;
  ELS_RETURN_IF_ERROR(FuseEachView(views, options.sensing, "eval ground", hooks,
                                   [&](const LoadedView& view, const FeatureMap& map) {
    ++out.views;
    // What grounding reads of the candidates, once for all of the view's expressions.
    ELS_ASSIGN_OR_RETURN(seen, ReadViewCandidates(view, map, options.candidates, options.space));
    const std::vector<Box>& candidates = seen.boxes;
    const CandidateReadings& read = seen.read;
    const std::vector<Box>& rects = read.rects;
    auto ground = [&](const DependencyTree& tree) { return Ground(tree, read.boxes, read.features, what, where, thresholds); };
    // A candidate's overlap with a scene object, in the space's own terms.
    auto overlap = [&](size_t j, int object) {
      const Box& truth = view.scene.object(object).box;
      return flat ? Iou2d(rects[j], ImageRect(truth, view.camera.camera)) : Iou3d(candidates[j], truth);
    };
    for (const Refexp& refexp : MakeRefexps(view.scene, view.Visible())) {
      ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(refexp.text));
      ELS_ASSIGN_OR_RETURN(grounding, ground(tree));
      GroundingTally& t = refexp.relational ? out.relations : out.attributes;
      ++t.total;
      if (grounding.ambiguous) {
        ++out.ambiguous;
        continue;
      }
      if (grounding.ranked.empty()) {
        ++out.nothing_fits;
        auto covering = [&](int object) {  // the candidate that overlaps a scene object most, at 0.5 or more, or -1
          int best = -1;
          double most = 0.5;
          for (size_t j = 0; j < candidates.size(); ++j)
            if (const double iou = overlap(j, object); iou >= most) best = static_cast<int>(j), most = iou;
          return best;
        };
        auto phrase_score = [&](int tree_object, int j) {
          return what.Score(tree.objects[tree_object].attributes, read.features[static_cast<size_t>(j)]);
        };
        auto cause = [&]() -> StatusOr<Unfitted> {
          const int target = covering(refexp.target);
          if (target < 0) return Unfitted::kTargetUnboxed;
          ELS_ASSIGN_OR_RETURN(target_score, phrase_score(grounding.referent, target));
          if (target_score < thresholds.min_unary) return Unfitted::kTargetPhrase;
          const int anchor = refexp.anchor >= 0 ? covering(refexp.anchor) : -1;
          if (anchor < 0) return Unfitted::kAnchorUnboxed;
          ELS_ASSIGN_OR_RETURN(anchor_score, phrase_score(grounding.referent == 0 ? 1 : 0, anchor));
          return anchor_score < thresholds.min_unary ? Unfitted::kAnchorPhrase : Unfitted::kRelation;
        };
        ELS_ASSIGN_OR_RETURN(c, cause());
        ++out.why[static_cast<size_t>(c)];
        continue;
      }
      ++t.answered;
      t.right += overlap(static_cast<size_t>(grounding.ranked[0].boxes[grounding.referent]), refexp.target) >= 0.5;
    }
    for (const Refexp& refexp : MakeFamilyRefexps(view.scene, view.Visible(), ViewSeed(view))) {
      ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(refexp.text));
      ELS_ASSIGN_OR_RETURN(grounding, ground(tree));
      const size_t f = static_cast<size_t>(
          std::find(RefexpFamilies().begin(), RefexpFamilies().end(), refexp.family) - RefexpFamilies().begin());
      GroundingTally& t = out.families[f];
      ++t.total;
      const int named = NamedCandidate(grounding);
      if (named < 0) continue;
      ++t.answered;
      t.right += overlap(static_cast<size_t>(named), refexp.target) >= 0.5;
    }
    return Status::Ok();
  }));
  return out;
}

StatusOr<std::optional<ViewInvariance>> MeasureViewInvariance(const std::vector<ViewFiles>& views, Sensing sensing,
                                                              const WhatModel& what, const EvalHooks& hooks) {
  double same[2] = {0, 0}, other[2] = {0, 0};
  int n_same = 0, n_other = 0;
  auto cosine = [](const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
    return static_cast<double>(a.dot(b) / std::max(1e-9f, a.norm() * b.norm()));
  };
  const std::vector<std::string> all_words = what.Words();
  // Each listed object's crop features and D_A word probabilities in a view.
  auto crops = [&](const LoadedView& view, const FeatureMap& map, const std::vector<int>& objects) {
    std::vector<std::pair<Eigen::VectorXf, Eigen::VectorXf>> out;
    for (int i : objects) {
      Eigen::VectorXf f = CropFeatures(map, view.scene.object(i).box), p(static_cast<int>(all_words.size()));
      for (size_t w = 0; w < all_words.size(); ++w)
        p[static_cast<int>(w)] = static_cast<float>(what.WordProbability(all_words[w], f).value());
      out.emplace_back(std::move(f), std::move(p));
    }
    return out;
  };
  FeatureMap a_map, b_map;
  for (const ViewFiles& a : views) {
    if (hooks.Interrupted()) return Interrupted();
    // The partner: azimuth + 180 at the same elevation, in the same scene.
    const int azimuth = std::atoi(a.stem.c_str() + 2);
    if (azimuth >= 180) continue;
    char partner[32];
    std::snprintf(partner, sizeof partner, "az%03d%s", azimuth + 180, a.stem.c_str() + 5);
    const ViewFiles b{a.scene_dir, partner};
    if (!std::filesystem::exists(b.scene_dir + "/" + b.stem + "_camera.json")) continue;
    ELS_ASSIGN_OR_RETURN(va, LoadView(a));
    ELS_ASSIGN_OR_RETURN(vb, LoadView(b));
    ELS_RETURN_IF_ERROR(FuseView(va.rgb, va.depth, va.camera.camera, sensing, a_map, hooks));
    ELS_RETURN_IF_ERROR(FuseView(vb.rgb, vb.depth, vb.camera.camera, sensing, b_map, hooks));
    const std::vector<int> in_a = va.Visible(), in_b = vb.Visible();
    std::vector<int> both;
    for (int i : in_a)
      if (std::find(in_b.begin(), in_b.end(), i) != in_b.end()) both.push_back(i);
    const auto from_a = crops(va, a_map, both), from_b = crops(vb, b_map, both);
    for (size_t i = 0; i < both.size(); ++i)
      for (size_t j = 0; j < both.size(); ++j) {
        double* into = i == j ? same : other;
        into[0] += cosine(from_a[i].first, from_b[j].first);
        into[1] += cosine(from_a[i].second, from_b[j].second);
        (i == j ? n_same : n_other) += 1;
      }
  }
  if (n_same == 0) return std::optional<ViewInvariance>();
  ViewInvariance v;
  v.features_same = same[0] / n_same;
  v.features_other = n_other ? other[0] / n_other : 0.0;
  v.words_same = same[1] / n_same;
  v.words_other = n_other ? other[1] / n_other : 0.0;
  v.objects = n_same;
  return std::optional<ViewInvariance>(v);
}

}  // namespace els
