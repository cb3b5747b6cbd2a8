// Lexicon: the words els understands and what each one means.
//
// CLEVR's domain in plain English: determiners, attribute adjectives (with
// synonyms), nouns (with plurals), copulas, instruction verbs, the words of
// spatial relations, "and", and punctuation. Meanings are canonical names
// ("grey" -> colour "gray", "balls" -> shape "sphere") shared by all of els.
// Immutable; thread-safe.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace els {

enum class WordClass {
  kDeterminer,  // a, an, the
  kColor,
  kSize,
  kMaterial,
  kNoun,        // cube, ..., object/thing ("object": any shape)
  kCopula,      // is, are
  kVerb,        // put, place, move, set
  kRelation,    // a word that only occurs inside relation phrases
  kAnd,
  kComma,
  kPeriod,
};

struct Lexeme {
  WordClass word_class;
  std::string_view meaning;  // canonical: "gray", "sphere", "the", "put", ...
};

/// The lexeme of a lower-case word, or nullopt.
std::optional<Lexeme> LookUp(std::string_view word);

/// Every word of the lexicon, for suggestions.
std::span<const std::string> KnownWords();

/// Canonical relation names, in a fixed order: left, right, front, behind,
/// left-behind, right-behind, left-front, right-front, in, on.
std::span<const std::string> RelationNames();

/// The longest relation phrase starting at `words[0]`: its canonical name and
/// how many words it takes ("to the left of" -> {"left", 4}), or nullopt.
std::optional<std::pair<std::string_view, size_t>> MatchRelation(std::span<const std::string> words);

/// The words of a relation phrase that means `name`, as els writes it
/// ("left" -> "left of", "left-front" -> "left in front of").
std::string_view RelationPhrase(std::string_view name);

}  // namespace els
