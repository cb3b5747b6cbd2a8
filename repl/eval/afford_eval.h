// Affordability accuracy on a labelled file: one "label<TAB>description" per
// line, label "affordable" or "impossible" (as ../shared/eval/afford_dev.tsv).
#pragma once

#include <string>
#include <vector>

#include "lang/dependency_tree.h"
#include "repl/eval/hooks.h"
#include "world/affordance.h"

namespace els {

struct LabelledDescription {
  int line = 0;  // 1-based, in its file
  bool affordable = false;
  DependencyTree tree;
};

/// The file's lines, parsed; an error names the file and line.
StatusOr<std::vector<LabelledDescription>> ReadLabelledDescriptions(const std::string& path);

struct AffordEval {
  int right = 0, total = 0;
  int judged_affordable = 0;
  long long canvases_to_affordable = 0;  // summed over those: how many canvases each verdict took
  std::vector<int> wrong_lines;  // judged against their label
};

/// Judges each description in `space`.
StatusOr<AffordEval> EvaluateAffordability(const std::vector<LabelledDescription>& items, const CanvasSpace& space,
                                           const AffordOptions& options, const EvalHooks& hooks);

}  // namespace els
