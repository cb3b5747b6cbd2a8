// Questions about a scene: CLEVR's nine question families as its generator
// writes them, and what people type.
//
// A question is a frame ("how many ... ?", "what color is ... ?", "are there
// more ... than ... ?") around one or two referring expressions, its parts.
// Each part is a dependency tree read by the referring-expression grammar
// (lang/parser.h: ParseQuestionPart), so the question's tree is the frame's
// kind plus its parts' trees, and its program (CLEVR's functional form) is
// read off them. Frames:
//   exist    is there a X | are there any X | are any X visible
//   count    how many X [are there] | what number of X [are there]
//   query    what ATTR is X | what is the ATTR of X | X is / has what ATTR |
//            what is X made of | X is made of what material | how big is X |
//            what ATTR does X have | what is X (its shape)
//   verify   is X VALUE | is X made of VALUE ("is the cube red")
//   compare  is X the same ATTR as Y | does X have the same ATTR as Y |
//            do X and Y have the same ATTR | is the ATTR of X the same as Y |
//            is X made of the same material as Y | are X and Y made of ... |
//            is X bigger / larger / smaller than Y
//   compare-count  are there more / fewer X than Y | is the number of X
//            greater / less than / the same as the number of Y | are there
//            the same / an equal number of X and Y | are there as many X as Y |
//            are all X VALUE (as many X as VALUE X)
// and "there is X; <question about it>" for any of them, "it" naming X.
// People's ways too: "how many X do you see / in total", "how many X are
// VALUE", "is anything left of X" (exist), "what is left of X", "which X is
// left of Y" (query shape), "what's".
// ATTR is color (colour), size, shape or material. Errors point at a column
// of the text. Pure; thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"

namespace els {

enum class QuestionKind { kExist, kCount, kQuery, kVerify, kCompare, kCompareCount };

/// "exist", "count", "query", "verify", "compare", "compare-count".
std::string_view Name(QuestionKind kind);

struct Question {
  QuestionKind kind = QuestionKind::kExist;
  std::string attribute;   // query, verify, compare: color, size, shape or material
  std::string value;       // verify: the value asked about ("is the cube red": red)
  /// compare-count: more, fewer or same; compare: "" (the same value), larger
  /// or smaller ("is X bigger than Y": X large and Y small)
  std::string comparison;
  /// The referring expressions it asks about: one, or two for the comparisons.
  std::vector<DependencyTree> parts;
};

/// Whether `text` is framed as a question: it ends with "?", or it (or its
/// part after the last ";") starts with a question's word: how, what, which,
/// is, are, do, does.
bool LooksLikeQuestion(std::string_view text);

StatusOr<Question> ParseQuestion(std::string_view text);

/// One step of a question's program, in CLEVR's function names: scene,
/// filter_color[red], unique, relate[left], same_size, union, intersect,
/// count, exist, query_shape, equal_color, greater_than, ...; each step reads
/// the outputs of earlier steps.
struct ProgramStep {
  std::string function;
  std::vector<int> inputs;  // indices of earlier steps
  bool operator==(const ProgramStep&) const = default;
};

std::vector<ProgramStep> QuestionProgram(const Question& question);

/// Whether the question asks about one object per part (query, verify,
/// compare: a value each) rather than a set (a count each).
bool AsksAboutOne(const Question& question);

/// The answer in CLEVR's words from what each part gives: its count, or its
/// one object's value of `attribute` (AsksAboutOne).
std::string AnswerFrom(const Question& question, const std::vector<int>& counts, const std::vector<std::string>& values);

/// "0 scene; 1 filter_color[red](0); ..." on one line.
std::string ProgramText(const std::vector<ProgramStep>& program);

}  // namespace els
