#include "vision/answering.h"

#include <algorithm>
#include <map>

#include "lang/base/format.h"
#include "lang/base/quote.h"
#include "world/attributes.h"

namespace els {
namespace {

// D_A's reading of one attribute of one candidate: its likeliest value, and
// the top two probabilities.
struct ValueReading {
  std::string value;
  double top = 0, second = 0;
};

// The words of mention m with its modifiers: "the cube behind the sphere".
std::string WholePhrase(const DependencyTree& t, int m) {
  int first = t.mentions[m].words.front(), last = t.mentions[m].words.back();
  auto extend = [&](auto&& self, int k) -> void {
    for (int w : t.mentions[k].words) first = std::min(first, w), last = std::max(last, w);
    for (int r : t.mentions[k].modifiers) {
      const Relation& rel = t.relations[r];
      for (int w : rel.clause_words) first = std::min(first, w);
      if (rel.object != k) self(self, rel.object);
    }
  };
  extend(extend, m);
  std::string out;
  for (int w = first; w <= last; ++w) out += (out.empty() ? "" : " ") + t.words[w].form;
  return out;
}

class Answerer {
 public:
  Answerer(const Question& q, const std::vector<Box>& candidates, const std::vector<Eigen::VectorXf>& features,
           const WhatModel& what, const WhereModel& where)
      : q_(q), candidates_(candidates), features_(features), what_(what), where_(where), words_(what.Words()) {}

  StatusOr<ValueReading> Read(int j, std::string_view attribute) {
    const auto key = std::make_pair(j, std::string(attribute));
    if (const auto it = values_.find(key); it != values_.end()) return it->second;
    ValueReading r;
    for (const std::string& value : ValueNames(attribute)) {
      if (std::find(words_.begin(), words_.end(), value) == words_.end()) continue;  // a value it was not trained on
      ELS_ASSIGN_OR_RETURN(p, what_.WordProbability(value, features_[j]));
      if (p > r.top) {
        r.second = r.top, r.top = p, r.value = value;
      } else if (p > r.second) {
        r.second = p;
      }
    }
    values_.emplace(key, r);
    return r;
  }

  // "large red metal cube": D_A's likeliest values.
  StatusOr<std::string> Describe(int j) {
    std::string out;
    for (const char* attribute : {"size", "color", "material", "shape"}) {
      ELS_ASSIGN_OR_RETURN(r, Read(j, attribute));
      out += (out.empty() ? "" : " ") + r.value;
    }
    return out;
  }

  // One reading of the question at `options`.
  struct Worked {
    std::string text;            // the answer, "" when none
    bool cannot_tell = false;
    std::string problem, doubt;
    std::vector<std::string> caveats;  // phrases taken below D_A's threshold, or nearly tied
    double margin = 1;           // D_A's margin of the values the answer rests on
    std::vector<Grounding> groundings;
    std::vector<int> referents;  // per part, the candidate asked about (query, compare)
  };

  StatusOr<Worked> Work(const GroundingOptions& base) {
    Worked w;
    GroundingOptions options = base;
    options.unique_anchors = true;
    options.referent_as_set = !AsksAboutOne(q_);
    std::vector<std::string> values;
    for (const DependencyTree& part : q_.parts) {
      ELS_ASSIGN_OR_RETURN(g, Ground(part, candidates_, features_, what_, where_, options));
      for (size_t m = 0; m < part.mentions.size() && w.problem.empty(); ++m) {
        const Grounding::Kept& kept = g.unique[m];
        if (static_cast<int>(m) != part.target && NamesOne(part, static_cast<int>(m)) && kept.candidate < 0)
          w.problem = "nothing is " + Quote(PhraseText(part, static_cast<int>(m)));
        const std::string phrase = Quote(PhraseText(part, static_cast<int>(m)));
        if (kept.rival >= 0 && static_cast<int>(m) != part.target) {
          w.margin *= 0.5;
          w.caveats.push_back(Format("%s could be candidate %d or %d", phrase.c_str(), kept.candidate + 1, kept.rival + 1));
        }
        if (kept.presupposed) {
          w.margin *= 0.5;
          w.caveats.push_back(Format("nothing fits %s at D_A's threshold; taking candidate %d (score %.2f)",
                                     phrase.c_str(), kept.candidate + 1, kept.score));
        }
      }
      w.groundings.push_back(std::move(g));
      if (!w.problem.empty()) return w;
      const Grounding& found = w.groundings.back();
      if (!AsksAboutOne(q_)) continue;
      if (found.ranked.empty()) {
        w.problem = "nothing is " + Quote(WholePhrase(part, part.target)) +
                    (found.problem.empty() ? "" : " (" + found.problem + ")");
        return w;
      }
      const int j = found.ranked[0].boxes[found.referent];
      ELS_ASSIGN_OR_RETURN(r, Read(j, q_.attribute));
      w.margin *= r.top / std::max(1e-9, r.top + r.second);
      if (r.second >= kTossUp * r.top) {
        w.cannot_tell = true;
        w.doubt = Format("D_A reads %s %d as %s %.2f, but another %s nearly as likely (%.2f)",
                         Quote(PhraseText(part, part.target)).c_str(), j + 1, r.value.c_str(), r.top,
                         q_.attribute.c_str(), r.second);
      }
      if (found.ambiguous) {
        const int k = found.ranked[1].boxes[found.referent];
        ELS_ASSIGN_OR_RETURN(other, Read(k, q_.attribute));
        if (other.value != r.value) {
          w.cannot_tell = true;
          w.doubt = Format("%s could be candidate %d (%s) or %d (%s), nearly as well",
                           Quote(PhraseText(part, part.target)).c_str(), j + 1, r.value.c_str(), k + 1,
                           other.value.c_str());
        }
      }
      w.referents.push_back(j);
      values.push_back(r.value);
    }
    if (w.cannot_tell) return w;
    std::vector<int> counts;
    for (const Grounding& g : w.groundings) counts.push_back(static_cast<int>(g.members.size()));
    w.text = AnswerFrom(q_, counts, values);
    return w;
  }

  Status Explain(const Worked& w, Answer& a) {
    for (size_t p = 0; p < q_.parts.size() && p < w.groundings.size(); ++p) {
      const DependencyTree& part = q_.parts[p];
      const Grounding& g = w.groundings[p];
      auto add = [&](int j, std::string role, double score, double probability) -> Status {
        ELS_ASSIGN_OR_RETURN(reading, Describe(j));
        a.evidence.push_back({static_cast<int>(p), j, std::move(role), score, std::move(reading), probability});
        return Status::Ok();
      };
      for (size_t m = 0; m < part.mentions.size(); ++m)
        if (g.unique[m].candidate >= 0 && static_cast<int>(m) != part.target)
          ELS_RETURN_IF_ERROR(add(g.unique[m].candidate, Quote(PhraseText(part, static_cast<int>(m))),
                                  g.unique[m].score, 0));
      if (!w.problem.empty()) continue;  // nothing was counted or asked about
      if (AsksAboutOne(q_)) {
        if (p >= w.referents.size()) continue;
        const int j = w.referents[p];
        ELS_ASSIGN_OR_RETURN(r, Read(j, q_.attribute));
        ELS_RETURN_IF_ERROR(add(j, "asked about", g.ranked[0].score, r.top));
      } else {
        for (size_t i = 0; i < g.members.size(); ++i)
          ELS_RETURN_IF_ERROR(add(g.members[i], "counted", ScoreOfMember(g, i), 0));
      }
    }
    return Status::Ok();
  }

 private:
  static double ScoreOfMember(const Grounding& g, size_t i) { return i < g.ranked.size() ? g.ranked[i].score : 0; }

  const Question& q_;
  const std::vector<Box>& candidates_;
  const std::vector<Eigen::VectorXf>& features_;
  const WhatModel& what_;
  const WhereModel& where_;
  const std::vector<std::string> words_;  // D_A's words
  std::map<std::pair<int, std::string>, ValueReading> values_;
};

GroundingOptions Shifted(const GroundingOptions& o, double by) {
  GroundingOptions s = o;
  auto shift = [by](double t) { return std::clamp(t + by, 0.05, 0.95); };
  s.min_unary = shift(o.min_unary);
  s.min_member = shift(o.min_member);
  s.min_pairwise = shift(o.min_pairwise);
  return s;
}

}  // namespace

StatusOr<Answer> AnswerQuestion(const Question& question, const std::vector<Box>& candidates,
                                const std::vector<Eigen::VectorXf>& features, const WhatModel& what,
                                const WhereModel& where, const GroundingOptions& options) {
  if (features.size() != candidates.size()) return InvalidArgument("one feature vector per candidate");
  const size_t parts = question.kind == QuestionKind::kCompare || question.kind == QuestionKind::kCompareCount ? 2 : 1;
  if (question.parts.size() != parts) return InvalidArgument("a question of this kind has " + std::to_string(parts) + " parts");
  Answerer answerer(question, candidates, features, what, where);
  ELS_ASSIGN_OR_RETURN(nominal, answerer.Work(options));
  Answer a;
  a.problem = nominal.problem;
  a.cannot_tell = nominal.cannot_tell;
  a.doubt = nominal.doubt;
  a.text = nominal.text;
  ELS_RETURN_IF_ERROR(answerer.Explain(nominal, a));
  if (!nominal.groundings.empty()) {
    const Grounding& g = nominal.groundings[0];
    if (!nominal.referents.empty()) a.referents = {nominal.referents[0]};
    else if (nominal.problem.empty()) a.referents = g.members;
  }
  if (!a.problem.empty() || a.cannot_tell) return a;
  ELS_ASSIGN_OR_RETURN(stricter, answerer.Work(Shifted(options, kThresholdShift)));
  ELS_ASSIGN_OR_RETURN(looser, answerer.Work(Shifted(options, -kThresholdShift)));
  auto says = [](const Answerer::Worked& w) {
    return !w.text.empty() ? w.text : w.cannot_tell ? "it cannot tell" : "nothing fits";
  };
  const bool strict = stricter.text == a.text, loose = looser.text == a.text;
  a.confidence = (1 + strict + loose) / 3.0 * nominal.margin;
  std::vector<std::string> doubts = nominal.caveats;
  if (!strict && !loose)
    doubts.push_back(Format("a stricter reading says %s, a looser one %s", says(stricter).c_str(), says(looser).c_str()));
  else if (!strict)
    doubts.push_back("a stricter reading says " + says(stricter));
  else if (!loose)
    doubts.push_back("a looser reading says " + says(looser));
  for (const std::string& d : doubts) a.doubt += (a.doubt.empty() ? "" : "; ") + d;
  return a;
}

}  // namespace els
