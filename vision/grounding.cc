#include "vision/grounding.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <span>

#include "lang/base/format.h"
#include "lang/lexicon.h"

#include "vision/detection_eval.h"
#include "vision/flat_space.h"
#include "world/attributes.h"

namespace els {

Box AsSeenFrom(const Box& box, const Camera& camera) {
  const Eigen::Vector3d forward = camera.X_WC.linear().col(2);
  const double turn = std::numbers::pi / 2 - std::atan2(forward.y(), forward.x());
  Box turned = box;
  turned.center = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * box.center;
  turned.yaw_rad = box.yaw_rad + turn;
  return turned;
}

std::vector<int> NearestCandidates(const std::vector<Box>& boxes, const std::vector<Box>& candidates, double within_m) {
  std::vector<int> out;
  for (const Box& b : boxes) {
    int nearest = -1;
    double best = within_m;
    for (size_t j = 0; j < candidates.size(); ++j) {
      const double d = (candidates[j].center - b.center).head<2>().norm();
      if (d <= best) best = d, nearest = static_cast<int>(j);
    }
    if (nearest >= 0 && std::find(out.begin(), out.end(), nearest) == out.end()) out.push_back(nearest);
  }
  return out;
}

int NamedCandidate(const Grounding& g) {
  if (g.plural) return g.members.size() == 1 ? g.members[0] : -1;
  return g.ranked.empty() || g.ambiguous ? -1 : g.ranked[0].boxes[g.referent];
}

CandidateReadings ReadInMap(const std::vector<Box>& candidates, const FeatureMap& map) {
  CandidateReadings r;
  r.boxes = candidates;
  for (const Box& box : candidates) r.features.push_back(CropFeatures(map, box));
  return r;
}

StatusOr<CandidateReadings> ReadInImage(const std::vector<Box>& candidates, const Camera& camera, const ImageRgb8& rgb) {
  if (rgb.width != camera.width || rgb.height != camera.height)
    return InvalidArgument("the image does not match the camera");
  CandidateReadings r;
  for (const Box& box : candidates) {
    r.rects.push_back(ImageRect(box, camera));
    r.boxes.push_back(FlatFromPixels(r.rects.back(), camera));
    r.features.push_back(ImageCropFeatures(rgb, r.rects.back()));
  }
  return r;
}

StatusOr<Grounding> GroundInImage(const DependencyTree& tree, const std::vector<Box>& candidates, const Camera& camera,
                                  const ImageRgb8& rgb, const WhatModel& what, const WhereModel& where,
                                  std::vector<Box>& rects, std::vector<int> discourse) {
  ELS_ASSIGN_OR_RETURN(read, ReadInImage(candidates, camera, rgb));
  rects = read.rects;
  GroundingOptions options;
  options.discourse = std::move(discourse);
  return Ground(tree, read.boxes, read.features, what, where, options);
}

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates, const FeatureMap& map,
                           const WhatModel& what, const WhereModel& where, const GroundingOptions& options) {
  const CandidateReadings read = ReadInMap(candidates, map);
  return Ground(tree, candidates, read.features, what, where, options);
}

namespace {

// The denotations of a tree's noun phrases over the candidates, bottom up.
class Evaluator {
 public:
  Evaluator(const DependencyTree& tree, const std::vector<Box>& candidates, const std::vector<Eigen::VectorXf>& features,
            const WhatModel& what, const WhereModel& where, const GroundingOptions& options)
      : t_(tree), candidates_(candidates), features_(features), what_(what), where_(where), options_(options),
        n_(static_cast<int>(candidates.size())), score_(tree.mentions.size()), unary_(tree.mentions.size()),
        anchor_(tree.relations.size()), pairwise_(tree.relations.size()), state_(tree.mentions.size(), 0),
        unique_(tree.mentions.size()) {
    seen_ = candidates;
    if (options.view)
      for (Box& b : seen_) b = AsSeenFrom(b, *options.view);
  }

  // Scores of mention m per candidate; 0: not a member.
  StatusOr<const std::vector<double>*> Den(int m) {
    if (state_[m] == 2) return &score_[m];
    if (state_[m] == 1) return InvalidArgument("a noun phrase refers to itself");
    state_[m] = 1;
    const Mention& mention = t_.mentions[m];
    std::vector<double>& score = score_[m];
    std::vector<double>& unary = unary_[m];
    score.assign(n_, 0.0);
    unary.assign(n_, 0.0);
    if (mention.pronoun) {
      if (mention.outside) {
        if (options_.discourse.empty())
          return InvalidArgument("\"" + t_.words[mention.noun].form +
                                 "\" refers to nothing: nothing has been named before it (ground a phrase first)");
        for (int j : options_.discourse) score[j] = unary[j] = 1;
      } else {
        const int defining = t_.objects[mention.object].mentions[0];
        ELS_ASSIGN_OR_RETURN(den, Den(defining));
        score = *den;
        unary = *den;
      }
    } else {
      const bool set = mention.plural || mention.ordinal > 0 || mention.count > 0 ||
                       (options_.referent_as_set && m == t_.target);
      for (int j = 0; j < n_; ++j) {
        ELS_ASSIGN_OR_RETURN(p, what_.Score(mention.attributes, features_[j]));
        unary[j] = p;
      }
      ELS_RETURN_IF_ERROR(Members(m, set ? options_.min_member : options_.min_unary));
      const bool one = options_.unique_anchors && NamesOne(t_, m) && !(options_.referent_as_set && m == t_.target);
      bool presupposed = false;
      if (one && Best(m) < 0 && options_.min_presupposed < options_.min_unary) {
        ELS_RETURN_IF_ERROR(Members(m, options_.min_presupposed));
        presupposed = Best(m) >= 0;
      }
      if (one) {
        const int best = Best(m);
        int rival = -1;
        for (int j = 0; j < n_ && best >= 0; ++j)
          if (j != best && score[j] >= options_.tie_ratio * score[best] && (rival < 0 || score[j] > score[rival])) rival = j;
        unique_[m] = {best, best < 0 ? 0.0 : score[best], presupposed, rival};
        if (m != t_.target)
          for (int j = 0; j < n_; ++j)
            if (j != best) score[j] = 0;
      }
    }
    state_[m] = 2;
    return &score_[m];
  }

  // Mention m's members from its unary scores at `threshold`: what "other"
  // leaves out, its modifiers, superlatives and ordinal applied.
  Status Members(int m, double threshold) {
    const Mention& mention = t_.mentions[m];
    std::vector<double>& score = score_[m];
    const std::vector<double>& unary = unary_[m];
    for (int j = 0; j < n_; ++j) score[j] = unary[j] >= threshold ? unary[j] : 0;
    // "any other X of the same colour as Y" leaves Y out by its relation;
    // "the other X" leaves out what was named before it, in the utterance
    // or else in the discourse.
    bool compares = false;
    for (int r : mention.modifiers) compares = compares || !SameAttribute(t_.relations[r].name).empty();
    if (mention.other && !compares) {
      bool named = false;
      for (int earlier = 0; earlier < m; ++earlier)
        if (state_[earlier] == 2 && t_.mentions[earlier].object != mention.object) {
          named = true;
          const int best = Best(earlier);
          if (best >= 0) score[best] = 0;
        }
      if (!named)
        for (int j : options_.discourse) score[j] = 0;
    }
    // Modifiers: "or" joins a relation to the one before it; groups intersect.
    std::vector<double> group;
    auto close = [&] {
      for (int j = 0; j < n_; ++j) score[j] *= group[j];
      group.clear();
    };
    for (int r : mention.modifiers) {
      const Relation& rel = t_.relations[r];
      if (rel.role != RelationRole::kModifier || IsSuperlative(rel.name)) continue;
      if (!rel.alternative && !group.empty()) close();
      if (group.empty()) group.assign(n_, 0.0);
      ELS_RETURN_IF_ERROR(Relate(r));
      for (int j = 0; j < n_; ++j) group[j] = std::max(group[j], pairwise_[r][j] * Anchor(r, j));
    }
    if (!group.empty()) close();
    for (int r : mention.modifiers)
      if (IsSuperlative(t_.relations[r].name)) ELS_RETURN_IF_ERROR(PickSuperlative(m, r));
    if (mention.ordinal > 0) ELS_RETURN_IF_ERROR(PickOrdinal(m));
    return Status::Ok();
  }

  // The best member of mention m, or -1.
  int Best(int m) const {
    int best = -1;
    for (int j = 0; j < n_; ++j)
      if (score_[m][j] > 0 && (best < 0 || score_[m][j] > score_[m][best])) best = j;
    return best;
  }

  // Relation r's best anchor for subject candidate j, and its pairwise score.
  int AnchorOf(int r, int j) const { return anchor_[r][j]; }
  double PairwiseOf(int r, int j) const { return pairwise_[r][j]; }
  double UnaryOf(int m, int j) const { return unary_[m][j]; }
  const std::vector<double>& ScoreOf(int m) const { return score_[m]; }
  const std::string& problem() const { return problem_; }
  const std::vector<Grounding::Kept>& unique() const { return unique_; }

 private:
  double Anchor(int r, int j) const {
    const int k = anchor_[r][j];
    return k < 0 ? 0 : score_[t_.relations[r].object][k];
  }

  // For each subject candidate, the anchor member that makes relation r hold best.
  Status Relate(int r) {
    const Relation& rel = t_.relations[r];
    ELS_ASSIGN_OR_RETURN(den, Den(rel.object));
    const std::vector<double>& object = *den;
    anchor_[r].assign(n_, -1);
    pairwise_[r].assign(n_, 0.0);
    const std::string_view same = SameAttribute(rel.name);
    const std::optional<std::pair<std::string_view, bool>> learned = LearnedRelation(rel.name);
    const std::vector<std::vector<double>>* reading = nullptr;
    if (!same.empty()) {
      ELS_RETURN_IF_ERROR(ReadAttribute(same));
      reading = &reading_[std::string(same)];
    }
    for (int j = 0; j < n_; ++j) {
      double best = 0;
      for (int k = 0; k < n_; ++k) {
        if (object[k] <= 0 || (k == j) != (rel.name == "is")) continue;
        double p = 1;
        if (reading != nullptr) {
          // Both read as the same value: the likeliest such value.
          p = 0;
          const std::vector<double>& a = (*reading)[j];
          const std::vector<double>& b = (*reading)[k];
          for (size_t v = 0; v < a.size(); ++v) p = std::max(p, a[v] * b[v]);
        } else if (learned) {
          const Box& subject = learned->second ? seen_[k] : seen_[j];
          const Box& anchor = learned->second ? seen_[j] : seen_[k];
          ELS_ASSIGN_OR_RETURN(d, where_.Probability(learned->first, subject, anchor));
          p = d;
        }
        if (p < options_.min_pairwise) continue;
        if (p * object[k] > best) best = p * object[k], anchor_[r][j] = k, pairwise_[r][j] = p;
      }
    }
    return Status::Ok();
  }

  // D_A's probability of each value of `attribute` for every candidate (one
  // detector per word: they need not sum to one).
  Status ReadAttribute(std::string_view attribute) {
    std::vector<std::vector<double>>& reading = reading_[std::string(attribute)];
    if (!reading.empty()) return Status::Ok();
    for (int j = 0; j < n_; ++j) {
      std::vector<double> p;
      for (const std::string& value : ValueNames(attribute)) {
        ELS_ASSIGN_OR_RETURN(w, what_.WordProbability(value, features_[j]));
        p.push_back(w);
      }
      reading.push_back(std::move(p));
    }
    return Status::Ok();
  }

  // Keeps only the member nearest to (or furthest from) the anchor's best
  // member, on the ground.
  Status PickSuperlative(int m, int r) {
    const Relation& rel = t_.relations[r];
    ELS_RETURN_IF_ERROR(Den(rel.object).status());
    anchor_[r].assign(n_, -1);
    pairwise_[r].assign(n_, 0.0);
    const int k = Best(rel.object);
    int pick = -1;
    double best = 0;
    for (int j = 0; j < n_ && k >= 0; ++j) {
      if (score_[m][j] <= 0 || j == k) continue;
      const double d = (candidates_[j].center - candidates_[k].center).head<2>().norm();
      const double v = rel.name == "closest" ? -d : d;
      if (pick < 0 || v > best) pick = j, best = v;
    }
    for (int j = 0; j < n_; ++j)
      if (j != pick) score_[m][j] = 0;
    if (pick >= 0) {
      anchor_[r][pick] = k, pairwise_[r][pick] = 1;
      score_[m][pick] *= score_[rel.object][k];
    }
    return Status::Ok();
  }

  // Keeps only the member at the ordinal's place along its side.
  Status PickOrdinal(int m) {
    const Mention& mention = t_.mentions[m];
    const std::string side = mention.from.empty() ? "left" : mention.from;
    std::vector<std::pair<double, int>> order;
    for (int j = 0; j < n_; ++j) {
      if (score_[m][j] <= 0) continue;
      double across, depth;
      if (options_.view) {
        const Eigen::Vector3d p = options_.view->Project(candidates_[j].center);
        across = p.x(), depth = p.z();
      } else {
        across = seen_[j].center.x(), depth = seen_[j].center.y();
      }
      const double key = side == "left" ? across : side == "right" ? -across : side == "front" ? depth : -depth;
      order.emplace_back(key, j);
    }
    std::stable_sort(order.begin(), order.end());
    std::vector<double> kept(n_, 0.0);
    if (mention.ordinal <= static_cast<int>(order.size())) {
      const int j = order[mention.ordinal - 1].second;
      kept[j] = score_[m][j];
    } else if (problem_.empty()) {
      problem_ = Format("\"%s\": %zu fit, so there is no %s from the %s", PhraseText(t_, m).c_str(), order.size(),
                        std::string(OrdinalWord(mention.ordinal)).c_str(), side.c_str());
    }
    score_[m] = std::move(kept);
    return Status::Ok();
  }

  const DependencyTree& t_;
  const std::vector<Box>& candidates_;
  const std::vector<Eigen::VectorXf>& features_;
  const WhatModel& what_;
  const WhereModel& where_;
  const GroundingOptions& options_;
  const int n_;
  std::vector<Box> seen_;
  std::vector<std::vector<double>> score_, unary_;     // per mention, per candidate
  std::vector<std::vector<int>> anchor_;               // per relation, per subject candidate
  std::vector<std::vector<double>> pairwise_;          // per relation, per subject candidate
  std::vector<int> state_;                             // per mention: 0 new, 1 in progress, 2 done
  std::map<std::string, std::vector<std::vector<double>>> reading_;
  std::string problem_;
  std::vector<Grounding::Kept> unique_;               // per mention
};

// The reading that puts mention m in candidate j, its anchors followed down.
void Walk(const DependencyTree& t, const Evaluator& e, int m, int j, Assignment& a) {
  const Mention& mention = t.mentions[m];
  if (a.boxes[mention.object] < 0) {
    a.boxes[mention.object] = j;
    a.unary[mention.object] = e.UnaryOf(m, j);
  }
  if (mention.pronoun && !mention.outside) {
    const int defining = t.objects[mention.object].mentions[0];
    if (defining != m && e.ScoreOf(defining)[j] > 0) Walk(t, e, defining, j, a);
    return;
  }
  // In each group of "or" alternatives, the one that scored.
  const std::vector<int>& mods = mention.modifiers;
  for (size_t i = 0; i < mods.size();) {
    size_t end = i + 1;
    while (end < mods.size() && t.relations[mods[end]].alternative) ++end;
    int chosen = -1;
    double best = 0;
    for (size_t g = i; g < end; ++g) {
      const int r = mods[g], k = e.AnchorOf(r, j);
      if (k < 0) continue;
      const double v = e.PairwiseOf(r, j) * e.ScoreOf(t.relations[r].object)[k];
      if (v > best) best = v, chosen = r;
    }
    if (chosen >= 0) {
      a.pairwise[chosen] = e.PairwiseOf(chosen, j);
      const int k = e.AnchorOf(chosen, j);
      if (a.boxes[t.mentions[t.relations[chosen].object].object] < 0) Walk(t, e, t.relations[chosen].object, k, a);
    }
    i = end;
  }
}

}  // namespace

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates,
                           const std::vector<Eigen::VectorXf>& features, const WhatModel& what, const WhereModel& where,
                           const GroundingOptions& options) {
  if (features.size() != candidates.size()) return InvalidArgument("one feature vector per candidate");
  if (tree.kind == UtteranceKind::kDescription) return InvalidArgument("only a referring expression can be grounded");
  for (int j : options.discourse)
    if (j < 0 || j >= static_cast<int>(candidates.size())) return InvalidArgument("a discourse candidate out of range");
  Evaluator e(tree, candidates, features, what, where, options);
  for (size_t m = 0; m < tree.mentions.size(); ++m) ELS_RETURN_IF_ERROR(e.Den(static_cast<int>(m)).status());
  const Mention& target = tree.mentions[tree.target];
  Grounding result;
  result.referent = target.object;
  result.plural = target.plural && target.ordinal == 0;
  const std::vector<double>& score = e.ScoreOf(tree.target);
  for (size_t j = 0; j < candidates.size(); ++j)
    if (score[j] > 0) result.members.push_back(static_cast<int>(j));
  std::stable_sort(result.members.begin(), result.members.end(), [&](int a, int b) { return score[a] > score[b]; });
  // Phrases the referent's reading does not reach: topics, an instruction's goal.
  std::vector<int> roots;
  for (const Clause& c : tree.clauses) roots.push_back(c.subject);
  if (tree.goal >= 0) roots.push_back(tree.relations[tree.goal].object);
  const int k = static_cast<int>(tree.objects.size());
  for (int j : result.members) {
    if (result.ranked.size() == 5) break;
    Assignment a;
    a.boxes.assign(k, -1);
    a.unary.assign(k, 0.0);
    a.pairwise.assign(tree.relations.size(), 0.0);
    a.score = score[j];
    Walk(tree, e, tree.target, j, a);
    for (int root : roots) {
      if (a.boxes[tree.mentions[root].object] >= 0) continue;
      int best = -1;  // the root's best member, a box not yet used if there is one
      for (int pass = 0; pass < 2 && best < 0; ++pass)
        for (size_t c = 0; c < candidates.size(); ++c) {
          const double s = e.ScoreOf(root)[c];
          const bool used = std::find(a.boxes.begin(), a.boxes.end(), static_cast<int>(c)) != a.boxes.end();
          if (s > 0 && (pass == 1 || !used) && (best < 0 || s > e.ScoreOf(root)[best])) best = static_cast<int>(c);
        }
      if (best >= 0) Walk(tree, e, root, best, a);
    }
    result.ranked.push_back(std::move(a));
  }
  if (target.count > 0 && static_cast<int>(result.members.size()) != target.count) {
    result.problem = Format("%zu fit \"%s\", not %d", result.members.size(), PhraseText(tree, tree.target).c_str(),
                            target.count);
    result.members.clear();
    result.ranked.clear();
  }
  if (result.members.empty() && result.problem.empty()) result.problem = e.problem();
  result.unique = e.unique();
  result.ambiguous = !result.plural && target.ordinal == 0 && result.ranked.size() > 1 &&
                     result.ranked[1].score >= options.tie_ratio * result.ranked[0].score;
  return result;
}

}  // namespace els
