// The words of one noun phrase, read the same way from typed text, the
// canonical tree text and CoNLL-U:
//   [determiner] [other] [ordinal [one] [of [the]]] [number] adjective* noun
//   [from [the] left|right|front|behind|back]
// or a pronoun: it, them, they, that one. A phrase with no determiner ("find
// small thing that is ...", "brown thing(s)") is definite unless it has a
// number ("two cubes are left of a ball"). Pure; thread-safe.
#pragma once

#include <span>
#include <string>

#include "lang/dependency_tree.h"

namespace els {

struct NounPhraseRead {
  size_t taken = 0;       // words of the phrase, when `error` is empty
  size_t error_at = 0;    // the word the error is about (may be one past the end)
  std::string error;      // "a second colour ...", or what was expected: "a noun (...)"
  bool expected = false;  // `error` names what was expected
};

/// Reads the phrase at the start of `forms` (lower-case words) into `m`:
/// its words are numbered from `first`, its noun is `first` + the noun's
/// place. `m.object`, `modifiers` are left alone.
NounPhraseRead ReadNounPhrase(std::span<const std::string> forms, int first, Mention& m);

/// Whether `forms` starts a noun phrase.
bool StartsNounPhrase(std::span<const std::string> forms);

/// The canonical side of "from the DIRECTION" ("back" -> "behind"), or "".
std::string_view OrdinalSide(std::string_view word);

}  // namespace els
