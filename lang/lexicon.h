// Lexicon: the words els understands and what each one means.
//
// CLEVR's domain in plain English, as people and CLEVR's generators write
// it: determiners and quantifiers, attribute adjectives (with synonyms),
// nouns (with plurals), ordinals and numbers, pronouns, relative pronouns,
// copulas, instruction verbs, the words of relation phrases, conjunctions,
// the words of questions' frames and punctuation. Meanings are canonical
// names ("grey" -> colour "gray", "balls" -> shape "sphere", "nineth" ->
// ordinal "9") shared by all of els.
// Immutable; thread-safe.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace els {

enum class WordClass {
  kDeterminer,  // a, an, the, any, both, every (meaning: a, the, any, both)
  kColor,
  kSize,
  kMaterial,
  kNoun,        // cube, ..., object/thing ("object": any shape)
  kOrdinal,     // first ... tenth, 1st ... 10th (meaning "1" ... "10"); last ("last");
                // leftmost, rightmost, frontmost, backmost ("1 left", ...)
  kNumber,      // one ... ten, 1 ... 10 (meaning "1" ... "10")
  kOther,       // other
  kPronoun,     // it, them, they (meaning "it" or "them")
  kRelative,    // that, which, who
  kCopula,      // is, are (meaning "is"); have, has (meaning "have")
  kThere,       // there ("there is a cube ...")
  kLead,        // find, look, at ("Find X; the Y behind it")
  kFrom,        // from ("the second cube from the left")
  kEither,      // either ("either A or B")
  kVerb,        // put, place, move, set; pick, grab, grasp, lift (PicksUp)
  kParticle,    // up, down ("pick up", "pick it up", "set it down left of ...")
  kRelation,    // a word that only occurs inside relation phrases
  kAnd,
  kOr,
  kComma,
  kPeriod,
  kSemicolon,
  kQuestion,    // the words of questions' frames: how, many, what, number, do,
                // more, fewer, than, its, ..., and "?" (lang/question.h)
};

struct Lexeme {
  WordClass word_class;
  std::string_view meaning;  // canonical: "gray", "sphere", "the", "put", ...
  bool plural = false;       // a plural noun or pronoun
};

/// The lexeme of a lower-case word, or nullopt. A noun with "(s)" after it
/// ("thing(s)", as CLEVR-Ref+ writes) is that noun's plural.
std::optional<Lexeme> LookUp(std::string_view word);

/// Whether an instruction's verb only picks its object up (pick, grab,
/// grasp, lift): such an instruction has no goal relation.
bool PicksUp(std::string_view verb);

/// Every word of the lexicon, for suggestions.
std::span<const std::string> KnownWords();

/// The relations the where modules learn, in a fixed order: left, right,
/// front, behind, left-behind, right-behind, left-front, right-front, in, on,
/// near.
std::span<const std::string> RelationNames();

/// Every relation a tree can carry: RelationNames(), then "under" (the
/// converse of "on"), "is" (the same object: "the balls that are A or B"),
/// same-color, same-size, same-shape, same-material ("of the same colour
/// as"), and the superlatives "closest" and "farthest" ("closest to",
/// "farthest from": the one member nearest to, or furthest from, the anchor).
std::span<const std::string> TreeRelationNames();

/// The learned relation `name` stands for and whether its two sides swap:
/// "under" -> {"on", true}; a learned name -> {name, false}; nullopt for the
/// others ("is", "same-...").
std::optional<std::pair<std::string_view, bool>> LearnedRelation(std::string_view name);

/// For "same-color" etc. the attribute compared ("color"), else "".
std::string_view SameAttribute(std::string_view name);

/// Whether `name` is a superlative: "closest" or "farthest".
bool IsSuperlative(std::string_view name);

/// The longest relation phrase starting at `words[0]` (its first 8 words; a
/// relation word read by its meaning, "colour" as "color"): its canonical name and
/// how many words it takes ("to the left of" -> {"left", 4}), or nullopt.
std::optional<std::pair<std::string_view, size_t>> MatchRelation(std::span<const std::string> words);

/// The diagonal of two directions ("behind", "left" -> "left-behind"), or "".
std::string_view Diagonal(std::string_view a, std::string_view b);

/// The words of a relation phrase that means `name`, as els writes it
/// ("left" -> "left of", "left-front" -> "left in front of").
std::string_view RelationPhrase(std::string_view name);

/// The ordinal word for 1 ... 10 ("first" ...), else "".
std::string_view OrdinalWord(int rank);

}  // namespace els
