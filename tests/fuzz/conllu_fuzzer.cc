// The CoNLL-U reader: no crash, leak or hang; a tree it accepts writes out
// as canonical text and reads back the same.
#include "lang/conllu.h"
#include "lang/tree_text.h"
#include "tests/fuzz/fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  els::StatusOr<els::DependencyTree> tree = els::TreeFromConllu(els::fuzz::Text(data, size));
  if (tree.ok()) {
    const std::string canonical = els::TreeToText(*tree);
    els::StatusOr<els::DependencyTree> back = els::TreeFromText(canonical);
    els::fuzz::Require(back.ok() && els::TreeToText(*back) == canonical);
  }
  return 0;
}
