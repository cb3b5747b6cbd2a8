#include "lang/parser.h"

#include <algorithm>
#include <cctype>

#include "lang/lexicon.h"
#include "lang/noun_phrase.h"
#include "lang/base/quote.h"
#include "lang/base/suggest.h"

namespace els {
namespace {

struct Token {
  std::string form;
  int column;  // 1-based, in characters
  Lexeme lexeme;
};

bool IsWordByte(unsigned char c) { return std::isalnum(c) || c >= 0x80 || c == '\''; }

// Characters (UTF-8 code points) before byte `i`, plus one.
int ColumnOf(std::string_view text, size_t i) {
  int column = 1;
  for (size_t k = 0; k < i && k < text.size(); ++k)
    if ((static_cast<unsigned char>(text[k]) & 0xC0) != 0x80) ++column;
  return column;
}

// ColumnOf for increasing byte offsets, in linear time overall.
class Columns {
 public:
  explicit Columns(std::string_view text) : text_(text) {}
  int At(size_t i) {
    if (i < byte_) byte_ = 0, column_ = 1;
    for (; byte_ < i && byte_ < text_.size(); ++byte_)
      if ((static_cast<unsigned char>(text_[byte_]) & 0xC0) != 0x80) ++column_;
    return column_;
  }

 private:
  std::string_view text_;
  size_t byte_ = 0;
  int column_ = 1;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text), columns_(text) {}

  StatusOr<std::vector<TypedWord>> Words() {
    ELS_RETURN_IF_ERROR(Tokenize());
    std::vector<TypedWord> words;
    for (const Token& t : tokens_) words.push_back({t.form, t.column});
    return words;
  }

  // A question's part: one referring expression (topics first), `words` of `text`.
  StatusOr<DependencyTree> ParsePart(std::span<const TypedWord> words) {
    question_part_ = true;
    for (const TypedWord& w : words) {
      const std::optional<Lexeme> lexeme = LookUp(w.form);
      if (!lexeme) return Error(w.column, "unknown word " + Quote(w.form));
      forms_.push_back(w.form);
      tokens_.push_back({w.form, w.column, *lexeme});
    }
    return Build();
  }

  StatusOr<DependencyTree> Parse() {
    ELS_RETURN_IF_ERROR(Tokenize());
    return Build();
  }

 private:
  StatusOr<DependencyTree> Build() {
    if (tokens_.empty()) return Incomplete(1, "empty utterance: expected a noun phrase such as \"a red cube\"");
    for (const Token& t : tokens_) {
      Word w;
      w.form = t.form;
      w.column = t.column;
      tree_.words.push_back(std::move(w));
    }
    if (At(WordClass::kVerb) && !question_part_) {
      ELS_RETURN_IF_ERROR(Instruction());
    } else {
      ELS_RETURN_IF_ERROR(Clauses());
    }
    ELS_RETURN_IF_ERROR(Resolve());
    AssignDependencies(tree_);
    return std::move(tree_);
  }

  // --- tokens -------------------------------------------------------------
  Status Tokenize() {
    size_t i = 0;
    while (i < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[i]);
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++i;
      } else if (c == ',' || c == '.' || c == ';' || c == '?') {
        Add(std::string(1, static_cast<char>(c)), i);
        ++i;
      } else if (IsWordByte(c)) {
        size_t j = i;
        while (j < text_.size() && (IsWordByte(static_cast<unsigned char>(text_[j])) || text_[j] == '-')) ++j;
        // "that's", "it's", "there's", "what's": the word and "is".
        if (j - i > 2 && text_.substr(j - 2, 2) == "'s") {
          std::string base(text_.substr(i, j - 2 - i));
          for (char& ch : base) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
          if (base == "that" || base == "which" || base == "it" || base == "there" || base == "who" ||
              base == "what") {
            ELS_RETURN_IF_ERROR(AddWord(i, j - 2));
            Add("is", j - 2);
            i = j;
            continue;
          }
        }
        // CLEVR-Ref+'s "thing(s)" is one word.
        const bool marked = text_.substr(j, 3) == "(s)" && text_[j - 1] != '-';
        // "left-behind" is "left behind".
        size_t start = i;
        for (size_t k = i; k <= j; ++k) {
          if (k == j || text_[k] == '-') {
            if (k > start) ELS_RETURN_IF_ERROR(AddWord(start, k == j && marked ? k + 3 : k));
            start = k + 1;
          }
        }
        i = marked ? j + 3 : j;
      } else {
        return Error(columns_.At(i), "unexpected character " + Quote(text_.substr(i, 1)));
      }
      if (tokens_.size() > 16 * static_cast<size_t>(kMaxMentions))
        return Error(tokens_.back().column, "utterance too long: at most " +
                                                std::to_string(16 * kMaxMentions) + " words");
    }
    return Status::Ok();
  }

  Status AddWord(size_t begin, size_t end) {
    std::string form(text_.substr(begin, end - begin));
    for (char& ch : form) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (!LookUp(form)) {
      return Error(columns_.At(begin),
                   "unknown word " + Quote(text_.substr(begin, end - begin)) + DidYouMean(form, KnownWords()));
    }
    Add(std::move(form), begin);
    return Status::Ok();
  }

  void Add(std::string form, size_t byte) {
    const Lexeme lexeme = *LookUp(form);
    forms_.push_back(form);
    tokens_.push_back({std::move(form), columns_.At(byte), lexeme});
  }

  // --- helpers ------------------------------------------------------------
  bool AtEnd() const { return pos_ >= tokens_.size(); }
  bool At(WordClass c, size_t ahead = 0) const {
    return pos_ + ahead < tokens_.size() && tokens_[pos_ + ahead].lexeme.word_class == c;
  }
  bool AtWord(std::string_view form, size_t ahead = 0) const {
    return pos_ + ahead < tokens_.size() && tokens_[pos_ + ahead].form == form;
  }
  std::span<const std::string> Rest(size_t at) const {
    return at >= forms_.size() ? std::span<const std::string>() : std::span<const std::string>(forms_).subspan(at);
  }
  std::optional<std::pair<std::string_view, size_t>> RelationAt(size_t at) const {
    if (at >= tokens_.size()) return std::nullopt;
    return MatchRelation(Rest(at).first(std::min<size_t>(8, forms_.size() - at)));
  }
  // A relative clause starts here: "that is", "which are", "that have".
  bool AtRelativeClause() const { return At(WordClass::kRelative) && At(WordClass::kCopula, 1); }
  // "and", "or", ",", ", and", ", or" before a next modifier; its length and
  // whether it was "or", or 0 when no modifier follows that way.
  std::pair<size_t, bool> Joiner(bool identity) const {
    size_t n = 0;
    if (At(WordClass::kComma)) ++n;
    bool alternative = false;
    if (At(WordClass::kAnd, n) || At(WordClass::kOr, n)) alternative = At(WordClass::kOr, n), ++n;
    if (n == 0) return {0, false};
    size_t next = pos_ + n;
    if (next < tokens_.size() && (forms_[next] == "both" || forms_[next] == "either") && RelationAt(next + 1)) ++next;
    if (RelationAt(next)) return {n, alternative};
    // "A or B" after "that are A": another identity.
    if (identity && StartsNounPhrase(Rest(next)) && !At(WordClass::kComma)) return {n, alternative};
    return {0, false};
  }

  int Column() const { return AtEnd() ? ColumnOf(text_, text_.size()) : tokens_[pos_].column; }
  std::string Previous() const { return pos_ == 0 ? "" : tokens_[pos_ - 1].form; }

  Status Error(int column, std::string_view message) const {
    return InvalidArgument(PointAt(text_, column, message));
  }
  Status Incomplete(int column, std::string_view message) const {
    return Status(StatusCode::kIncomplete, PointAt(text_, column, message));
  }
  // An error at the current token, or kIncomplete at the end of input.
  Status Expected(const std::string& what) const {
    if (AtEnd()) return Incomplete(Column(), "expected " + what + " after " + Quote(Previous()));
    return Error(Column(), "expected " + what + ", got " + Quote(tokens_[pos_].form));
  }

  // --- grammar ------------------------------------------------------------
  // NP: lang/noun_phrase.h.
  StatusOr<int> NounPhrase() {
    if (static_cast<int>(tree_.mentions.size()) >= kMaxMentions)
      return Error(Column(), "too many noun phrases: at most " + std::to_string(kMaxMentions));
    if (!StartsNounPhrase(Rest(pos_))) return Expected("a noun phrase such as \"a red cube\"");
    Mention m;
    const NounPhraseRead read = ReadNounPhrase(Rest(pos_), static_cast<int>(pos_), m);
    if (!read.error.empty()) {
      pos_ += read.error_at;
      if (read.expected) return Expected(read.error);
      return Error(Column(), read.error);
    }
    pos_ += read.taken;
    tree_.mentions.push_back(std::move(m));
    return static_cast<int>(tree_.mentions.size()) - 1;
  }

  // A relation phrase, or two directions joined by "and" before one noun
  // phrase ("behind and to the left of": a diagonal).
  std::optional<std::pair<std::string, size_t>> RelationPhraseAt(size_t at) const {
    const auto rel = RelationAt(at);
    if (!rel) return std::nullopt;
    const size_t after = at + rel->second;
    if (after < tokens_.size() && tokens_[after].lexeme.word_class == WordClass::kAnd) {
      if (const auto second = RelationAt(after + 1)) {
        const std::string_view diagonal = Diagonal(rel->first, second->first);
        if (!diagonal.empty()) return std::pair<std::string, size_t>(diagonal, rel->second + 1 + second->second);
      }
    }
    return std::pair<std::string, size_t>(rel->first, rel->second);
  }

  // A relation phrase (none for identity) and its noun phrase (with that
  // phrase's own modifiers), related to `subject`. Returns the relation's index.
  StatusOr<int> RelatedPhrase(int subject, RelationRole role, int depth, bool identity, std::vector<int> clause_words,
                              bool alternative, bool conjunct) {
    Relation r;
    if (identity) {
      r.name = "is";
    } else {
      const auto rel = RelationPhraseAt(pos_);
      if (!rel) return Expected("a relation such as \"left of\", \"behind\" or \"in\"");
      r.name = rel->first;
      for (size_t k = 0; k < rel->second; ++k) r.words.push_back(static_cast<int>(pos_++));
    }
    r.subject = subject;
    r.role = role;
    r.clause_words = std::move(clause_words);
    r.alternative = alternative;
    r.conjunct = conjunct;
    ELS_ASSIGN_OR_RETURN(object, NounPhrase());
    r.object = object;
    tree_.relations.push_back(std::move(r));
    const int index = static_cast<int>(tree_.relations.size()) - 1;
    ELS_RETURN_IF_ERROR(Modifiers(object, depth + 1));
    return index;
  }

  // Relation phrases and relative clauses that modify `mention`, nearest
  // attachment: "and" / "or" / "," before one goes back to the previous.
  Status Modifiers(int mention, int depth) {
    if (depth > kMaxMentions) return Error(Column(), "relations nest too deeply");
    bool in_clause = false, identity = false;
    while (true) {
      const std::vector<int>& mods = tree_.mentions[mention].modifiers;
      std::vector<int> clause_words;
      bool alternative = false, conjunct = false, is_identity = false;
      if (const auto [joiner, alt] = mods.empty() ? std::pair<size_t, bool>{0, false} : Joiner(identity); joiner > 0) {
        pos_ += joiner;
        alternative = alt;
        conjunct = in_clause;
        if (AtWord("both") || AtWord("either")) clause_words.push_back(static_cast<int>(pos_++));
        is_identity = !RelationAt(pos_);
      } else if (AtRelativeClause() || (question_part_ && depth == 0 && mods.empty() && At(WordClass::kCopula))) {
        // In a question's part a copula after the subject opens the clause:
        // "(how many) cubes are left of the ball" is "cubes that are left of the ball".
        const size_t opener = At(WordClass::kCopula) ? 1 : 2;
        const bool have = tokens_[pos_ + opener - 1].lexeme.meaning == "have";
        for (size_t k = 0; k < opener; ++k) clause_words.push_back(static_cast<int>(pos_++));
        if (AtWord("either") || (AtWord("both") && RelationAt(pos_ + 1))) clause_words.push_back(static_cast<int>(pos_++));
        is_identity = !RelationAt(pos_);
        if (is_identity && (have || !StartsNounPhrase(Rest(pos_))))
          return Expected(have ? "\"the same color as\", \"the same size as\", ..."
                               : "a relation such as \"left of\" or a noun phrase");
        in_clause = true;
      } else if (!RelationAt(pos_)) {
        return Status::Ok();
      }
      identity = is_identity;
      ELS_ASSIGN_OR_RETURN(r, RelatedPhrase(mention, RelationRole::kModifier, depth, is_identity,
                                            std::move(clause_words), alternative, conjunct));
      tree_.mentions[mention].modifiers.push_back(r);
    }
  }

  // Clause := [find | look at | there is] NP modifiers [copula relation NP ((and | ,) relation NP)*]
  Status ClauseAt(Clause& clause) {
    if (AtWord("find")) {
      clause.lead.push_back(static_cast<int>(pos_++));
    } else if (AtWord("look") && AtWord("at", 1)) {
      clause.lead = {static_cast<int>(pos_), static_cast<int>(pos_ + 1)};
      pos_ += 2;
    } else if (At(WordClass::kThere) && At(WordClass::kCopula, 1)) {
      clause.lead = {static_cast<int>(pos_), static_cast<int>(pos_ + 1)};
      pos_ += 2;
    }
    ELS_ASSIGN_OR_RETURN(subject, NounPhrase());
    clause.subject = subject;
    ELS_RETURN_IF_ERROR(Modifiers(subject, 0));
    if (!At(WordClass::kCopula) || !clause.lead.empty()) return Status::Ok();
    clause.copula = static_cast<int>(pos_++);
    while (true) {
      std::vector<int> clause_words;
      if (AtWord("both") && RelationAt(pos_ + 1)) clause_words.push_back(static_cast<int>(pos_++));
      ELS_ASSIGN_OR_RETURN(r, RelatedPhrase(subject, RelationRole::kPredicate, 0, false, std::move(clause_words),
                                            false, false));
      clause.predicates.push_back(r);
      const size_t joiner = Joiner(false).first;
      if (joiner == 0 || At(WordClass::kOr, joiner - 1)) return Status::Ok();
      pos_ += joiner;
    }
  }

  Status Clauses() {
    while (true) {
      Clause clause;
      ELS_RETURN_IF_ERROR(ClauseAt(clause));
      tree_.clauses.push_back(std::move(clause));
      if (AtEnd()) break;
      // Between clauses: ",", "and", ", and", ";" or "."; a full stop may end it all.
      const size_t before = pos_;
      if (At(WordClass::kPeriod) || At(WordClass::kSemicolon)) {
        ++pos_;
      } else {
        if (At(WordClass::kComma)) ++pos_;
        if (At(WordClass::kAnd)) ++pos_;
      }
      const bool separated = pos_ > before;
      if (AtEnd()) {
        if (tokens_[pos_ - 1].lexeme.word_class == WordClass::kPeriod) break;
        return Expected("a noun phrase such as \"a red cube\"");
      }
      if (!separated) return Expected("\",\", \"and\" or \".\" between clauses");
    }
    bool described = false;
    for (const Clause& c : tree_.clauses)
      described = described || c.copula >= 0 || (!c.lead.empty() && tree_.words[c.lead[0]].form == "there");
    const Clause& last = tree_.clauses.back();
    const bool indefinite = !tree_.mentions[tree_.clauses[0].subject].definite && tree_.clauses[0].lead.empty();
    if ((described || indefinite) && !question_part_) {
      tree_.kind = UtteranceKind::kDescription;
      return Status::Ok();
    }
    tree_.kind = UtteranceKind::kReferringExpression;
    for (size_t c = 0; c + 1 < tree_.clauses.size(); ++c) {
      if (!tree_.clauses[c].lead.empty()) continue;
      const int second = tree_.mentions[tree_.clauses[c + 1].subject].words[0];
      return Error(tree_.words[second].column,
                   "a referring expression names one object; this starts another (a description "
                   "introduces its objects with \"a\"; \"find X; the Y behind it\" names a topic first)");
    }
    tree_.target = last.subject;
    return Status::Ok();
  }

  // Instruction := verb NP modifiers; the last relation of the NP itself is
  // the goal. A verb that picks up ("pick up NP", "pick NP up") has none;
  // another may have "down" after its NP ("set it down left of ...").
  Status Instruction() {
    tree_.kind = UtteranceKind::kInstruction;
    tree_.verb = tokens_[pos_++].lexeme.meaning;
    const bool pick = PicksUp(tree_.verb);
    auto particle = [&](std::string_view word) {
      if (At(WordClass::kParticle) && tokens_[pos_].lexeme.meaning == word) ++pos_;
    };
    if (pick) particle("up");
    ELS_ASSIGN_OR_RETURN(target, NounPhrase());
    if (!pick) particle("down");
    ELS_RETURN_IF_ERROR(Modifiers(target, 0));
    Mention& m = tree_.mentions[target];
    if (pick) {
      particle("up");
      tree_.target = target;
      if (At(WordClass::kPeriod)) ++pos_;
      if (!AtEnd()) return Error(Column(), "unexpected " + Quote(tokens_[pos_].form) + " after the instruction");
      return Status::Ok();
    }
    if (m.modifiers.empty() || !LearnedRelation(tree_.relations[m.modifiers.back()].name))
      return Expected("where to " + tree_.verb + " it: a relation such as \"left of\"");
    tree_.target = target;
    tree_.goal = m.modifiers.back();
    m.modifiers.pop_back();
    Relation& goal = tree_.relations[tree_.goal];
    goal.role = RelationRole::kGoal;
    goal.alternative = goal.conjunct = false;
    if (At(WordClass::kPeriod)) ++pos_;
    if (!AtEnd()) return Error(Column(), "unexpected " + Quote(tokens_[pos_].form) + " after the instruction");
    return Status::Ok();
  }

  Status Resolve() { return ResolveObjects(tree_, tree_.kind == UtteranceKind::kDescription, text_); }
  std::string_view text_;
  Columns columns_;
  std::vector<Token> tokens_;
  std::vector<std::string> forms_;  // the tokens' forms, for relation matching
  size_t pos_ = 0;
  bool question_part_ = false;  // a question's part: a referring expression, "there is X;" a topic
  DependencyTree tree_;
};

}  // namespace

namespace {

bool Fits(const Attributes& object, const Attributes& mention, bool exact) {
  auto fits = [&](const std::string& o, const std::string& m) { return m.empty() || o == m || (!exact && o.empty()); };
  return fits(object.shape, mention.shape) && fits(object.color, mention.color) && fits(object.size, mention.size) &&
         fits(object.material, mention.material);
}

// Whether mention m is (through relations) a modifier of mention k.
bool Modifies(const DependencyTree& t, int m, int k) {
  for (int depth = 0; depth <= kMaxMentions; ++depth) {
    int subject = -1;
    for (const Relation& r : t.relations)
      if (r.object == m) subject = r.subject;
    if (subject < 0) return false;
    if (subject == k) return true;
    m = subject;
  }
  return false;
}

}  // namespace

Status ResolveObjects(DependencyTree& tree, bool refer_back, std::string_view text) {
  tree.objects.clear();
  // The clause each mention is in: clauses start at their subjects.
  auto clause_of = [&](int mention) {
    int c = -1;
    for (size_t k = 0; k < tree.clauses.size(); ++k)
      if (tree.clauses[k].subject <= mention) c = static_cast<int>(k);
    return c;
  };
  for (size_t i = 0; i < tree.mentions.size(); ++i) {
    Mention& m = tree.mentions[i];
    int object = -1;
    if (m.pronoun) {
      // A pronoun is the subject of the clause before its own; in the first
      // clause, the nearest phrase before it that it does not modify.
      const int c = clause_of(static_cast<int>(i));
      int antecedent = c > 0 ? tree.clauses[c - 1].subject : -1;
      for (int k = static_cast<int>(i) - 1; k >= 0 && antecedent < 0; --k)
        if (!tree.mentions[k].pronoun && !Modifies(tree, static_cast<int>(i), k)) antecedent = k;
      m.outside = antecedent < 0;
      if (!m.outside) object = tree.mentions[antecedent].object;
    } else if (refer_back && m.definite) {
      std::vector<int> exact, loose;
      for (size_t o = 0; o < tree.objects.size(); ++o) {
        if (Fits(tree.objects[o].attributes, m.attributes, true)) exact.push_back(static_cast<int>(o));
        if (Fits(tree.objects[o].attributes, m.attributes, false)) loose.push_back(static_cast<int>(o));
      }
      const std::vector<int>& found = exact.empty() ? loose : exact;
      const int column = tree.words[m.words[0]].column;
      const std::string phrase = PhraseText(tree, static_cast<int>(i));
      // "the ball that is behind a cylinder" describes its object: a new one.
      if (found.empty() && m.modifiers.empty()) {
        const std::string hint = phrase.starts_with("the ") ? " (" + Quote("a " + phrase.substr(4)) + ")" : "";
        return InvalidArgument(PointAt(text, column, Quote(phrase) + " refers back to no earlier object; introduce it with \"a\"" + hint));
      }
      if (found.size() > 1)
        return InvalidArgument(PointAt(text, column, Quote(phrase) + " is ambiguous: it could be object " + std::to_string(found[0] + 1) +
                               " (" + tree.objects[found[0]].attributes.Describe() + ") or object " +
                               std::to_string(found[1] + 1) + " (" + tree.objects[found[1]].attributes.Describe() +
                               "); say which"));
      if (!found.empty()) object = found[0];
    }
    if (object < 0) {
      tree.objects.emplace_back();
      object = static_cast<int>(tree.objects.size()) - 1;
    }
    m.object = object;
    tree.objects[object].attributes.Absorb(m.attributes);  // it fits: no conflict
    tree.objects[object].mentions.push_back(static_cast<int>(i));
  }
  return Status::Ok();
}

std::string PointAt(std::string_view text, int column, std::string_view message) {
  // A window of at most 60 characters around the column.
  std::vector<size_t> starts;  // byte offset of each character
  for (size_t i = 0; i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  const int n = static_cast<int>(starts.size());
  const int first = std::max(0, std::min(column - 1 - 30, n - 60));
  const int last = std::min(n, first + 60);
  std::string shown;
  for (int c = first; c < last; ++c) {
    const size_t b = starts[c], e = c + 1 < n ? starts[c + 1] : text.size();
    for (size_t k = b; k < e; ++k) {
      const auto u = static_cast<unsigned char>(text[k]);
      shown += (u < 0x20 || u == 0x7f) ? ' ' : text[k];  // control characters would break the caret
    }
  }
  std::string out = "column " + std::to_string(column) + ": " + std::string(message) + "\n  ";
  out += (first > 0 ? "..." : "") + shown + (last < n ? "..." : "");
  out += "\n  " + std::string((first > 0 ? 3 : 0) + std::max(0, column - 1 - first), ' ') + "^";
  return out;
}

namespace {
Status CheckLength(std::string_view text) {
  if (text.size() <= kMaxUtteranceBytes) return Status::Ok();
  return InvalidArgument("utterance too long: " + std::to_string(text.size()) + " bytes, at most " +
                         std::to_string(kMaxUtteranceBytes));
}
}  // namespace

StatusOr<DependencyTree> ParseUtterance(std::string_view text) {
  ELS_RETURN_IF_ERROR(CheckLength(text));
  return Parser(text).Parse();
}

StatusOr<std::vector<TypedWord>> TokenizeUtterance(std::string_view text) {
  ELS_RETURN_IF_ERROR(CheckLength(text));
  return Parser(text).Words();
}

StatusOr<DependencyTree> ParseQuestionPart(std::string_view text, std::span<const TypedWord> words) {
  ELS_RETURN_IF_ERROR(CheckLength(text));
  return Parser(text).ParsePart(words);
}

std::vector<DependencyTree> AlternativeReadings(const DependencyTree& tree, size_t limit) {
  std::vector<DependencyTree> readings = {tree};
  // Relations in word order; predicates and goals are fixed.
  std::vector<int> order(tree.relations.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto start = [&](int r) {  // the relation's first word ("is" has none: its noun's)
    const Relation& rel = tree.relations[r];
    return !rel.clause_words.empty() ? rel.clause_words[0] : !rel.words.empty() ? rel.words[0]
                                                                                : tree.mentions[rel.object].noun;
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return start(a) < start(b); });
  // A relative clause's relations (and "or", "is", "same as") say what they modify.
  auto fixed = [&](const Relation& r) {
    return !r.clause_words.empty() || r.alternative || r.conjunct || !LearnedRelation(r.name);
  };
  std::vector<int> subject(tree.relations.size());
  auto emit = [&] {
    DependencyTree t = tree;
    for (Mention& m : t.mentions) m.modifiers.clear();
    for (int r : order) {
      t.relations[r].subject = subject[r];
      if (t.relations[r].role == RelationRole::kModifier) t.mentions[subject[r]].modifiers.push_back(r);
    }
    if (t.mentions != tree.mentions) {
      AssignDependencies(t);
      readings.push_back(std::move(t));
    }
  };
  // `open`: the noun phrases a next modifier may attach to, outermost first.
  auto search = [&](auto&& self, size_t k, std::vector<int> open) -> void {
    if (readings.size() >= limit) return;
    if (k == order.size()) return emit();
    const Relation& r = tree.relations[order[k]];
    if (r.role == RelationRole::kModifier && fixed(r)) {
      subject[order[k]] = r.subject;
      const auto at = std::find(open.begin(), open.end(), r.subject);
      std::vector<int> next(open.begin(), at == open.end() ? open.begin() : at + 1);
      if (at == open.end()) next.push_back(r.subject);
      next.push_back(r.object);
      return self(self, k + 1, next);
    }
    if (r.role != RelationRole::kModifier || std::find(open.begin(), open.end(), r.subject) == open.end()) {
      // A predicate, a goal or a new chain: only its object stays open (and
      // a new chain's subject).
      subject[order[k]] = r.subject;
      if (r.role == RelationRole::kModifier) return self(self, k + 1, {r.subject, r.object});
      self(self, k + 1, {r.object});
      return;
    }
    for (size_t i = open.size(); i-- > 0;) {  // nearest first
      subject[order[k]] = open[i];
      std::vector<int> next(open.begin(), open.begin() + static_cast<long>(i) + 1);
      next.push_back(r.object);
      self(self, k + 1, next);
    }
  };
  search(search, 0, {});
  return readings;
}

}  // namespace els
