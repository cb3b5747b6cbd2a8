// libFuzzer target for the readers of lang/: typed utterances, questions,
// the canonical tree text and CoNLL-U. Besides crashes, leaks and hangs it
// checks the round trips (a parsed tree written as canonical text or
// CoNLL-U reads back to the same canonical text), that a question's
// program reads only earlier steps, and that the steps of an utterance of
// several instructions keep its length in characters and parse on their own.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lang/conllu.h"
#include "lang/parser.h"
#include "lang/question.h"
#include "lang/steps.h"
#include "lang/tree_text.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  els::StatusOr<els::DependencyTree> tree = els::ParseUtterance(text);
  if (tree.ok()) {
    const std::string canonical = els::TreeToText(*tree);
    els::StatusOr<els::DependencyTree> back = els::TreeFromText(canonical);
    if (!back.ok() || els::TreeToText(*back) != canonical) __builtin_trap();
    els::StatusOr<els::DependencyTree> conllu = els::TreeFromConllu(els::TreeToConllu(*tree, text));
    if (!conllu.ok() || els::TreeToText(*conllu) != canonical) __builtin_trap();
    for (const els::DependencyTree& reading : els::AlternativeReadings(*tree, 4))
      if (els::TreeFromText(els::TreeToText(reading)).status().code() == els::StatusCode::kInternal) __builtin_trap();
  }
  els::StatusOr<els::Question> question = els::ParseQuestion(text);
  if (question.ok()) {
    const std::vector<els::ProgramStep> program = els::QuestionProgram(*question);
    for (size_t i = 0; i < program.size(); ++i)
      for (int input : program[i].inputs)
        if (input < 0 || static_cast<size_t>(input) >= i) __builtin_trap();
    for (const els::DependencyTree& part : question->parts)
      if (part.target < 0 || part.target >= static_cast<int>(part.mentions.size())) __builtin_trap();
  }
  auto characters = [](std::string_view s) {
    size_t n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
  };
  const std::vector<std::string> steps = els::SplitSteps(text);
  if (steps.empty()) __builtin_trap();
  if (steps.size() > 1)
    for (const std::string& step : steps) {
      if (characters(step) != characters(text)) __builtin_trap();
      (void)els::ParseUtterance(step);
    }
  (void)els::TreeFromText(text);
  (void)els::TreeFromConllu(text);
  return 0;
}
