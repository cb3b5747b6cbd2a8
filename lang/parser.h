// Parsing typed utterances into dependency trees.
//
// Descriptions ("a red cube is left of a blue sphere, the blue sphere is
// behind a cylinder."), referring expressions ("the cube left of the red
// sphere") and instructions ("put the cube in the bowl"). A relation phrase
// attaches to the nearest noun phrase before it; after "and" or a comma it
// joins the previous relation's head ("a cube left of a ball and behind a
// bowl": both relations are the cube's). In a description a definite noun
// phrase refers back to the one earlier object it fits.
//
// Errors give the column, a window of the input with a caret under the
// place, and what was expected or the closest known words. Input that stops
// where more must follow (after "and", "a red") fails with kIncomplete, so
// that a shell can ask for a continuation line. Thread-safe.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"

namespace els {

inline constexpr int kMaxMentions = 64;   // noun phrases in one utterance
inline constexpr size_t kMaxUtteranceBytes = 1 << 20;

StatusOr<DependencyTree> ParseUtterance(std::string_view text);

/// A typed word: its lower-case form and 1-based column in the text.
struct TypedWord {
  std::string form;
  int column = 0;
  bool operator==(const TypedWord&) const = default;
};

/// The words of `text` as the parser reads them ("that's" is "that is", "?"
/// a word); an error at an unknown word or character.
StatusOr<std::vector<TypedWord>> TokenizeUtterance(std::string_view text);

/// `words` (of `text`, for errors) as one referring expression about a scene,
/// the way a question's parts are: "there is X;" names a topic for a later
/// "it", and a copula after the first noun phrase opens its relative clause
/// ("cubes are left of the ball": "cubes that are left of the ball").
StatusOr<DependencyTree> ParseQuestionPart(std::string_view text, std::span<const TypedWord> words);

/// The readings of the tree's modifiers: each relation phrase may modify any
/// noun phrase before it that is still open (keeping the tree projective).
/// The first reading is `tree` itself (nearest attachment); at most `limit`.
std::vector<DependencyTree> AlternativeReadings(const DependencyTree& tree, size_t limit = 16);

/// Assigns every mention its object. With `refer_back`, a definite phrase
/// names the one earlier object it fits, an error pointing into `text` when
/// none or several do; otherwise every phrase is an object of its own.
Status ResolveObjects(DependencyTree& tree, bool refer_back, std::string_view text);

/// "column C: MESSAGE", then the input around C and a caret under it.
std::string PointAt(std::string_view text, int column, std::string_view message);

}  // namespace els
