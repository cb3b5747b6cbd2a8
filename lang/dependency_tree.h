// DependencyTree: what an utterance says, as words with heads and as the
// objects and spatial relations it mentions.
//
// Three views of one parse, all filled by the parser:
//  - words: every token with its head word and Universal Dependencies
//    relation (what CoNLL-U shows);
//  - mentions: the noun phrases, each resolved to an object (a definite
//    "the red cube" that matches an earlier mention refers back to it);
//  - relations: canonical spatial relations between two mentions, each a
//    modifier of a noun phrase, a predicate of a clause ("X is left of Y"),
//    or an instruction's goal.
// A plain value type.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/base/status.h"

namespace els {

enum class UtteranceKind { kDescription, kReferringExpression, kInstruction };

/// "description", "refexp", "instruction".
std::string_view Name(UtteranceKind kind);

/// What a noun phrase says of its object; an empty field is unconstrained
/// (shape "" for "object" / "thing").
struct Attributes {
  std::string shape, color, size, material;

  /// "large red cube", "object" when nothing is said.
  std::string Describe() const;
  /// Takes what `other` says where this says nothing. Where both say
  /// something different, keeps this and returns the two values ("red",
  /// "blue"); else nullopt.
  std::optional<std::pair<std::string, std::string>> Absorb(const Attributes& other);
  bool operator==(const Attributes&) const = default;
};

struct Word {
  std::string form;     // as typed, lower-cased ("thing(s)" stays so)
  int column = 0;       // 1-based character column in the input, 0 if made up
  int head = -1;        // index of the head word, -1 for the root
  std::string deprel;   // UD relation: root, det, amod, nummod, nsubj, cop, case, fixed, nmod, acl:relcl, obj, obl, conj, cc, cc:preconj, mark, punct
  std::string upos;     // UD part of speech: DET, ADJ, NUM, NOUN, PRON, AUX, VERB, ADP, CCONJ, SCONJ, PUNCT
  bool operator==(const Word&) const = default;
};

/// A noun phrase. Its words are [determiner] [other] [ordinal [one of
/// the]] [number] adjectives* noun [from [the] DIRECTION], or a pronoun
/// ("it", "them", "that one"). It denotes a set: the candidates its
/// attributes fit and its modifiers allow; an ordinal then picks one of
/// them, counted from `from` ("the second cube from the left").
struct Mention {
  int object = -1;          // index into objects
  bool definite = false;    // "the", "both", "any", a bare noun or a pronoun (true); "a", "an" (false)
  Attributes attributes;
  std::vector<int> words;   // the phrase's own words, in order
  int noun = -1;            // the noun's (or pronoun's) word index: the phrase's head
  std::vector<int> modifiers;  // relations that modify this phrase, in order
  bool plural = false;      // "cubes", "thing(s)", "both", "them"
  int count = 0;            // "two cubes": 2; "both": 2; 0 when unsaid
  int ordinal = 0;          // "the second ...": 2; 0 when none
  std::string from;         // the ordinal's side: left, right, front, behind; "" unsaid
  bool other = false;       // "any other", "the other": not what was named before
  bool pronoun = false;     // "it", "them", "that one": `object` is its antecedent's
  bool outside = false;     // a pronoun whose antecedent is before the utterance (the discourse's)
  bool operator==(const Mention&) const = default;
};

enum class RelationRole { kModifier, kPredicate, kGoal };

struct Relation {
  std::string name;         // canonical: left, right, front, behind, left-behind, ...
  int subject = -1;         // mention that is `name` of ...
  int object = -1;          // ... this mention
  RelationRole role = RelationRole::kModifier;
  std::vector<int> words;   // the words of the relation phrase; none for "is"
  /// A relative clause's words before the relation phrase: "that", "are",
  /// "both", "either" (the first relation of a clause has them).
  std::vector<int> clause_words;
  bool alternative = false;  // joined to the modifier before it by "or": the two are a union
  bool conjunct = false;     // joined by "and" / "or" to the relative clause before it
  bool operator==(const Relation&) const = default;
};

/// One sentence-like part of a description: a subject noun phrase and, after
/// a copula, its predicate relations; or a lone noun phrase with modifiers.
struct Clause {
  int subject = -1;         // mention
  int copula = -1;          // the word "is" / "are", or -1
  std::vector<int> predicates;  // relations, in order
  /// Words before the subject: "there is", "find", "look at". In a referring
  /// expression every clause but the last names a topic for a later "it".
  std::vector<int> lead;
  bool operator==(const Clause&) const = default;
};

struct ObjectEntry {
  Attributes attributes;    // the union of what its mentions say
  std::vector<int> mentions;
  bool operator==(const ObjectEntry&) const = default;
};

struct DependencyTree {
  UtteranceKind kind = UtteranceKind::kDescription;
  std::vector<Word> words;
  std::vector<Mention> mentions;
  std::vector<Relation> relations;
  std::vector<ObjectEntry> objects;
  std::vector<Clause> clauses;  // description: its clauses; refexp: topics, then the referent's, copula-free
  std::string verb;             // instruction: put, place, move, set; or one that PicksUp
  int target = -1;              // instruction: the mention to move; refexp: the referent
  int goal = -1;                // instruction: the goal relation (-1 when the verb PicksUp)

  bool operator==(const DependencyTree&) const = default;
};

/// The scene a description states, in the relations the where modules
/// learn: "X under Y" becomes "Y on X". An error for what one scene cannot
/// be drawn from: a number, an ordinal, "the same colour as", "is", or an
/// "it" from before the utterance.
StatusOr<DependencyTree> StatedScene(const DependencyTree& tree);

/// Whether mention m names one object, as CLEVR's "unique" reads "the cube":
/// a singular phrase with "the" (or none), an ordinal, or a topic's subject
/// ("there is a cube; ..."). A pronoun names what its antecedent does, so
/// not itself.
bool NamesOne(const DependencyTree& tree, int mention);

/// Whether a pronoun of the tree names something from before the utterance
/// (Mention::outside): the discourse's.
bool SaysItFromBefore(const DependencyTree& tree);

/// A mention's own words, space-separated ("the second one of the cube(s) from left").
std::string PhraseText(const DependencyTree& tree, int mention);

/// Fills every word's head, deprel and upos from the tree's phrases: det and
/// amod under the noun; a relation phrase's first word is the case marker of
/// its noun, the others "fixed" on it; a modifying phrase's noun is nmod of
/// the noun it modifies; a copula clause is headed by its first predicate's
/// noun (nsubj, cop; further predicates conj); clauses after the first are
/// conj of the first; an instruction's verb is the root with obj and obl;
/// "and" (cc) and punctuation go with the conjunct that follows them, a
/// final full stop with the root.
void AssignDependencies(DependencyTree& tree);

}  // namespace els
