#include "repl/eval/afford_eval.h"

#include "lang/base/file.h"
#include "lang/base/lines.h"
#include "lang/parser.h"

namespace els {

StatusOr<std::vector<LabelledDescription>> ReadLabelledDescriptions(const std::string& path) {
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  std::vector<LabelledDescription> items;
  const std::vector<std::string_view> lines = SplitLines(text);
  for (size_t i = 0; i < lines.size(); ++i) {
    const int line_number = static_cast<int>(i) + 1;
    const std::string line(lines[i]);
    if (line.empty()) continue;
    const size_t tab = line.find('\t');
    const std::string label = line.substr(0, tab);
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (tab == std::string::npos || (label != "affordable" && label != "impossible"))
      return Corrupt(where + "expected affordable|impossible TAB description");
    StatusOr<DependencyTree> tree = ParseUtterance(line.substr(tab + 1));
    if (!tree.ok()) return Status(tree.status().code(), where + tree.status().message());
    items.push_back({line_number, label == "affordable", std::move(*tree)});
  }
  if (items.empty()) return Corrupt(InFile(path, "no labelled descriptions (affordable|impossible TAB description)"));
  return items;
}

StatusOr<AffordEval> EvaluateAffordability(const std::vector<LabelledDescription>& items, const CanvasSpace& space,
                                           const AffordOptions& options, const EvalHooks& hooks) {
  AffordEval out;
  for (const LabelledDescription& item : items) {
    if (hooks.Interrupted()) return Interrupted();
    ELS_ASSIGN_OR_RETURN(judged, Afford(item.tree, space, options));
    ++out.total;
    if (judged.affordable) {
      ++out.judged_affordable;
      out.canvases_to_affordable += judged.tries;
    }
    if (judged.affordable == item.affordable) {
      ++out.right;
    } else {
      out.wrong_lines.push_back(item.line);
    }
  }
  return out;
}

}  // namespace els
