// Question answering measured: CLEVR's questions beside official renders
// (a file like ../shared/eval/clevr_public/questions.tsv: image TAB family
// TAB answer TAB question, the images NNNNNN_rgb.png, _depth.png and
// _camera.json beside it, words read as seen from each camera), or
// questions made on each view of a dataset split (MakeQuestions, world
// directions, the truth over the view's visible objects). Each is answered
// from the one view fused alone; right when the answer is the true word. "I
// cannot tell" and a false premise count as wrong and are tallied apart.
#pragma once

#include <string>
#include <vector>

#include "repl/eval/view_fusion.h"
#include "vision/grounding.h"
#include "world/space.h"

namespace els {

class WhatModel;
class WhereModel;

struct QuestionTally {
  int total = 0, right = 0;
  int cannot_tell = 0, no_answer = 0;  // of the wrong ones
  double Accuracy() const { return total ? static_cast<double>(right) / total : 0; }
};

struct QuestionEval {
  std::vector<std::string> families;   // in order of first appearance
  std::vector<QuestionTally> by_family;
  std::vector<std::string> types;      // answer types: yes/no, count, color, size, shape, material
  std::vector<QuestionTally> by_type;
  QuestionTally all;
  int unparsed = 0;                    // questions the parser refused (counted wrong)
  int views = 0;
  std::vector<std::string> wrong;      // "WHERE: said X, not Y: QUESTION"
};

/// `file`: a CLEVR question file beside its renders.
StatusOr<QuestionEval> EvaluateClevrQuestions(const std::string& file, Sensing sensing, const WhatModel& what,
                                              const WhereModel& where, const EvalHooks& hooks);

struct QuestionEvalOptions {
  Space space = Space::k3d;
  Sensing sensing = Sensing::kRgbd;
  Candidates candidates = Candidates::kProposals;
  int per_family = 3;  // questions of each family per view
};

StatusOr<QuestionEval> EvaluateDatasetQuestions(const std::vector<ViewFiles>& views, const QuestionEvalOptions& options,
                                                const WhatModel& what, const WhereModel& where, const EvalHooks& hooks);

}  // namespace els
