#include "repl/eval/question_eval.h"

#include <algorithm>

#include "lang/base/file.h"
#include "lang/base/lines.h"
#include "lang/base/number.h"
#include "lang/question.h"
#include "repl/eval/clevr_eval.h"
#include "vision/answering.h"
#include "vision/proposals.h"
#include "vision/refexps.h"
#include "world/attributes.h"

namespace els {
namespace {

// "yes/no", "count", or the attribute whose value the answer is.
std::string AnswerType(const std::string& answer) {
  if (answer == "yes" || answer == "no") return "yes/no";
  if (ParseInt(answer)) return "count";
  for (const char* attribute : {"color", "size", "shape", "material"}) {
    const auto names = ValueNames(attribute);
    if (std::find(names.begin(), names.end(), answer) != names.end()) return attribute;
  }
  return "other";
}

QuestionTally& Tally(std::vector<std::string>& names, std::vector<QuestionTally>& tallies, const std::string& name) {
  const auto at = std::find(names.begin(), names.end(), name);
  if (at != names.end()) return tallies[static_cast<size_t>(at - names.begin())];
  names.push_back(name);
  tallies.emplace_back();
  return tallies.back();
}

// Answers one question and counts it.
Status Score(const std::string& text, const std::string& family, const std::string& truth, const std::string& where_text,
             const std::vector<Box>& boxes, const std::vector<Eigen::VectorXf>& features, const WhatModel& what,
             const WhereModel& where, const GroundingOptions& options, QuestionEval& out) {
  QuestionTally* tallies[] = {&Tally(out.families, out.by_family, family),
                              &Tally(out.types, out.by_type, AnswerType(truth)), &out.all};
  StatusOr<Question> question = ParseQuestion(text);
  std::string said;
  bool cannot_tell = false, no_answer = false;
  if (!question.ok()) {
    ++out.unparsed;
    said = "(unparsed: " + question.status().message().substr(0, question.status().message().find('\n')) + ")";
  } else {
    ELS_ASSIGN_OR_RETURN(answer, AnswerQuestion(*question, boxes, features, what, where, options));
    said = answer.text;
    cannot_tell = answer.cannot_tell;
    no_answer = !answer.problem.empty();
    if (cannot_tell) said = "(cannot tell)";
    if (no_answer) said = "(no answer: " + answer.problem + ")";
  }
  const bool right = said == truth;
  for (QuestionTally* t : tallies) {
    ++t->total;
    t->right += right;
    t->cannot_tell += cannot_tell;
    t->no_answer += no_answer;
  }
  if (!right) out.wrong.push_back(where_text + ": said " + said + ", not " + truth + ": " + text);
  return Status::Ok();
}

}  // namespace

StatusOr<QuestionEval> EvaluateClevrQuestions(const std::string& file, Sensing sensing, const WhatModel& what,
                                              const WhereModel& where, const EvalHooks& hooks) {
  const std::string dir = file.find('/') == std::string::npos ? "." : file.substr(0, file.rfind('/'));
  ELS_ASSIGN_OR_RETURN(lines, ReadFile(file));
  QuestionEval out;
  FeatureMap map;
  long long loaded = -1;
  GroundingOptions options;
  std::vector<Box> candidates;
  CandidateReadings read;
  const std::vector<std::string_view> rows = SplitLines(lines);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (hooks.Interrupted()) return Interrupted();
    if (hooks.progress) hooks.progress("ask --eval", static_cast<int>(i), static_cast<int>(rows.size()));
    const std::string line(rows[i]);
    if (line.empty()) continue;
    const std::string where_text = file + ":" + std::to_string(i + 1);
    const std::vector<std::string> fields = TabFields(line);
    if (fields.size() != 4) return Corrupt(where_text + ": expected image TAB family TAB answer TAB question");
    const std::optional<long long> image = ParseInt(fields[0]);
    if (!image || *image < 0) return Corrupt(where_text + ": bad image index " + fields[0]);
    if (loaded != *image) {
      ELS_ASSIGN_OR_RETURN(camera, LoadClevrImage(dir, *image, sensing, map, hooks));
      options.view = camera;
      loaded = *image;
      ++out.views;
      candidates.clear();
      for (const Proposal& p : ProposeBoxes(map)) candidates.push_back(p.box);
      read = ReadInMap(candidates, map);
    }
    ELS_RETURN_IF_ERROR(Score(fields[3], fields[1], fields[2], where_text, candidates, read.features, what, where,
                              options, out));
  }
  return out;
}

StatusOr<QuestionEval> EvaluateDatasetQuestions(const std::vector<ViewFiles>& views, const QuestionEvalOptions& options,
                                                const WhatModel& what, const WhereModel& where, const EvalHooks& hooks) {
  QuestionEval out;
  for (const std::string& family : QuestionFamilies()) Tally(out.families, out.by_family, family);
  const GroundingOptions thresholds;
  ELS_RETURN_IF_ERROR(FuseEachView(views, options.sensing, "ask --eval", hooks,
                                   [&](const LoadedView& view, const FeatureMap& map) -> Status {
    ++out.views;
    ELS_ASSIGN_OR_RETURN(seen, ReadViewCandidates(view, map, options.candidates, options.space));
    const ViewFiles& files = views[static_cast<size_t>(out.views - 1)];
    const std::string where_text = files.scene_dir + "/" + files.stem;
    for (const MadeQuestion& q : MakeQuestions(view.scene, view.Visible(), ViewSeed(view), options.per_family))
      ELS_RETURN_IF_ERROR(Score(q.text, q.family, q.answer, where_text, seen.read.boxes, seen.read.features, what,
                                where, thresholds, out));
    return Status::Ok();
  }));
  return out;
}

}  // namespace els
