// The canonical tree text reader: no crash, leak or hang; a tree it accepts
// writes out as the same text and as CoNLL-U that reads back to it.
#include "lang/conllu.h"
#include "lang/tree_text.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  els::StatusOr<els::DependencyTree> tree = els::TreeFromText(els::fuzz::Text(data, size));
  if (tree.ok()) {
    const std::string canonical = els::TreeToText(*tree);
    els::StatusOr<els::DependencyTree> back = els::TreeFromConllu(els::TreeToConllu(*tree, "fuzz"));
    els::fuzz::Require(back.ok() && els::TreeToText(*back) == canonical);
  }
  return 0;
}
