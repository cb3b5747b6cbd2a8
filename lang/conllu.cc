#include "lang/conllu.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "lang/lexicon.h"
#include "lang/noun_phrase.h"
#include "lang/parser.h"
#include "lang/base/quote.h"

namespace els {
namespace {

std::vector<std::string> Split(std::string_view line, char sep) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t end = line.find(sep, start);
    fields.emplace_back(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

struct Row {
  std::string form, upos, deprel;
  int head;  // 0-based, -1 root
  int object;  // from MISC Object=N, or -1
  int line;
};

class Builder {
 public:
  explicit Builder(std::vector<Row> rows) : rows_(std::move(rows)) {}

  StatusOr<DependencyTree> Build() {
    const int n = static_cast<int>(rows_.size());
    children_.assign(n, {});
    for (int i = 0; i < n; ++i) {
      Word w;
      w.form = rows_[i].form;
      w.column = i + 1;
      tree_.words.push_back(w);
      if (rows_[i].head >= 0) children_[rows_[i].head].push_back(i);
    }
    // Noun phrases: each noun (or pronoun) with its det, amod and nummod
    // children, an ordinal's "one of the" and "from the left".
    for (int i = 0; i < n; ++i) {
      std::optional<Lexeme> lexeme = LookUp(rows_[i].form);
      if (!lexeme) return Error(i, "unknown word " + Quote(rows_[i].form));
      const bool one = rows_[i].form == "one" && rows_[i].deprel != "fixed" && rows_[i].deprel != "nummod";
      if (lexeme->word_class == WordClass::kNoun || lexeme->word_class == WordClass::kPronoun || one)
        ELS_RETURN_IF_ERROR(NounPhrase(i));
    }
    if (tree_.mentions.empty()) return Error(0, "no noun in the sentence");
    int root = -1;
    for (int i = 0; i < n; ++i)
      if (rows_[i].head < 0) root = root < 0 ? i : -2;
    if (root < 0) return Error(0, root == -1 ? "no word has HEAD 0" : "two words have HEAD 0");
    if (LookUp(rows_[root].form)->word_class == WordClass::kVerb) {
      ELS_RETURN_IF_ERROR(Instruction(root));
    } else {
      ELS_RETURN_IF_ERROR(Clauses(root));
    }
    // Modifiers: nouns whose deprel is nmod or acl:relcl, under the noun
    // they modify; a conj of a modifier's noun is another modifier of the
    // same phrase.
    for (size_t m = 0; m < tree_.mentions.size(); ++m) {
      const int noun = tree_.mentions[m].noun;
      const std::string& d = rows_[noun].deprel;
      const int head = rows_[noun].head >= 0 && mention_of_.count(rows_[noun].head) ? mention_of_[rows_[noun].head] : -1;
      if (d == "nmod" || d == "acl:relcl") {
        if (head < 0) return Error(noun, d + " must depend on a noun");
        ELS_ASSIGN_OR_RETURN(r, Relate(head, static_cast<int>(m), RelationRole::kModifier));
        (void)r;
      } else if (d == "conj" && head >= 0) {
        int before = -1;
        for (size_t r = 0; r < tree_.relations.size(); ++r)
          if (tree_.relations[r].object == head && tree_.relations[r].role == RelationRole::kModifier) before = static_cast<int>(r);
        if (before < 0) continue;  // a predicate or a clause: Clauses() took it
        ELS_ASSIGN_OR_RETURN(r, Relate(tree_.relations[before].subject, static_cast<int>(m), RelationRole::kModifier));
        tree_.relations[r].conjunct = true;
      }
    }
    // Each phrase's modifiers in word order.
    for (size_t r = 0; r < tree_.relations.size(); ++r)
      if (tree_.relations[r].role == RelationRole::kModifier)
        tree_.mentions[tree_.relations[r].subject].modifiers.push_back(static_cast<int>(r));
    if (tree_.kind != UtteranceKind::kInstruction) {
      bool copula = false;
      for (const Clause& c : tree_.clauses) copula = copula || c.copula >= 0;
      const bool indefinite = !tree_.mentions[tree_.clauses[0].subject].definite && tree_.clauses[0].lead.empty();
      tree_.kind = copula || indefinite ? UtteranceKind::kDescription : UtteranceKind::kReferringExpression;
      for (const Clause& c : tree_.clauses)
        if (!c.lead.empty() && rows_[c.lead[0]].form == "there") tree_.kind = UtteranceKind::kDescription;
      if (tree_.kind == UtteranceKind::kReferringExpression) {
        for (size_t c = 0; c + 1 < tree_.clauses.size(); ++c)
          if (tree_.clauses[c].lead.empty())
            return Error(root, "a referring expression names one object (a topic before it has \"find\" or \"look at\")");
        tree_.target = tree_.clauses.back().subject;
      }
    }
    ELS_RETURN_IF_ERROR(Connected());
    ELS_RETURN_IF_ERROR(Objects());
    AssignDependencies(tree_);
    return std::move(tree_);
  }

 private:
  Status Error(int row, std::string_view message) const {
    return InvalidArgument("CoNLL-U line " + std::to_string(rows_.empty() ? 0 : rows_[row].line) + ": " +
                           std::string(message));
  }

  Status NounPhrase(int noun) {
    std::vector<int> words = {noun};
    for (int c : children_[noun]) {
      const std::string& d = rows_[c].deprel;
      if (d == "det" || d == "amod" || d == "nummod") {
        words.push_back(c);
        for (int f : children_[c])
          if (rows_[f].deprel == "fixed") words.push_back(f);
      } else if (d == "nmod" && !OrdinalSide(rows_[c].form).empty()) {
        words.push_back(c);
        for (int f : children_[c])
          if (rows_[f].deprel == "case" || rows_[f].deprel == "det") words.push_back(f);
      }
    }
    std::sort(words.begin(), words.end());
    std::vector<std::string> forms;
    for (int w : words) forms.push_back(rows_[w].form);
    Mention m;
    const NounPhraseRead read = ReadNounPhrase(forms, 0, m);
    if (!read.error.empty() || read.taken != forms.size()) {
      const size_t at = std::min(read.error.empty() ? read.taken : read.error_at, forms.size() - 1);
      return Error(words[at], "the noun phrase of " + Quote(rows_[noun].form) + ": " +
                                  (read.error.empty() ? "unexpected " + Quote(forms[at])
                                   : read.expected    ? "expected " + read.error
                                                      : read.error));
    }
    for (int& w : m.words) w = words[w];
    m.noun = words[m.noun];
    if (m.noun != noun) return Error(noun, Quote(rows_[noun].form) + " heads a noun phrase but is not its noun");
    mention_of_[noun] = static_cast<int>(tree_.mentions.size());
    tree_.mentions.push_back(std::move(m));
    return Status::Ok();
  }

  // The relation phrase that marks `object`'s noun (case + fixed).
  StatusOr<int> Relate(int subject, int object, RelationRole role) {
    const int noun = tree_.mentions[object].noun;
    int marker = -1;
    Relation r;
    for (int c : children_[noun]) {
      const std::string& d = rows_[c].deprel;
      if (d == "case") marker = c;
      if (d == "nsubj" && rows_[noun].deprel != "root" && role == RelationRole::kModifier) r.clause_words.push_back(c);
      if ((d == "cop" && role == RelationRole::kModifier) || d == "cc:preconj") r.clause_words.push_back(c);
      if (d == "cc" && rows_[c].form == "or") r.alternative = true;
    }
    std::sort(r.clause_words.begin(), r.clause_words.end());
    r.subject = subject;
    r.object = object;
    r.role = role;
    const std::string& d = rows_[noun].deprel;
    if (marker < 0) {
      if (role != RelationRole::kModifier || (d != "acl:relcl" && d != "conj"))
        return Error(noun, Quote(rows_[noun].form) + " has no relation phrase (case)");
      r.name = "is";
      tree_.relations.push_back(std::move(r));
      return static_cast<int>(tree_.relations.size()) - 1;
    }
    r.words.push_back(marker);
    for (int c : children_[marker])
      if (rows_[c].deprel == "fixed") r.words.push_back(c);
    std::sort(r.words.begin() + 1, r.words.end());
    std::vector<std::string> forms;
    for (int w : r.words) {
      for (const std::string& part : Split(rows_[w].form, '-')) forms.push_back(part);
    }
    std::string joined = rows_[marker].form;
    for (size_t k = 1; k < r.words.size(); ++k) joined += "-" + rows_[r.words[k]].form;
    bool canonical = false;
    for (const std::string& name : TreeRelationNames()) canonical = canonical || name == joined;
    if (canonical) {
      r.name = joined;
    } else if (auto name = PhraseName(forms)) {
      r.name = *name;
    } else {
      return Error(marker, "not a relation: " + Quote(joined));
    }
    if (role != RelationRole::kModifier && !LearnedRelation(r.name))
      return Error(marker, Quote(joined) + " is not a place: only a modifier can say it");
    tree_.relations.push_back(std::move(r));
    return static_cast<int>(tree_.relations.size()) - 1;
  }

  // The relation that `forms` say in full: one phrase, or two directions
  // joined by "and" ("behind and to the left of").
  static std::optional<std::string> PhraseName(const std::vector<std::string>& forms) {
    std::optional<std::pair<std::string_view, size_t>> match = MatchRelation(forms);
    if (match && match->second == forms.size()) return std::string(match->first);
    if (!match || match->second >= forms.size() || forms[match->second] != "and") return std::nullopt;
    const std::span<const std::string> rest = std::span<const std::string>(forms).subspan(match->second + 1);
    std::optional<std::pair<std::string_view, size_t>> second = MatchRelation(rest);
    if (!second || second->second != rest.size()) return std::nullopt;
    const std::string_view diagonal = Diagonal(match->first, second->first);
    if (diagonal.empty()) return std::nullopt;
    return std::string(diagonal);
  }

  int Child(int word, const char* deprel) const {
    for (int c : children_[word])
      if (rows_[c].deprel == deprel) return c;
    return -1;
  }

  Status Clauses(int root) {
    // A conjunct of the root with its own subject (or with no relation
    // phrase) heads a clause of its own; other conjuncts are predicates.
    auto clause_head = [&](int c) { return Child(c, "nsubj") >= 0 || Child(c, "case") < 0; };
    std::vector<int> heads = {root};
    for (int c : children_[root])
      if (rows_[c].deprel == "conj" && clause_head(c)) heads.push_back(c);
    for (int head : heads) {
      if (!mention_of_.count(head)) return Error(head, "a clause is headed by a noun");
      Clause clause;
      for (int c : children_[head])
        if (rows_[c].deprel == "mark") clause.lead.push_back(c);
      const int subject = Child(head, "nsubj");
      if (subject < 0) {
        clause.subject = mention_of_[head];
      } else {
        if (!mention_of_.count(subject)) return Error(subject, "nsubj must be a noun");
        clause.subject = mention_of_[subject];
        clause.copula = Child(head, "cop");
        if (clause.copula < 0) return Error(head, "a clause with nsubj needs its cop");
        ELS_ASSIGN_OR_RETURN(first, Relate(clause.subject, mention_of_[head], RelationRole::kPredicate));
        clause.predicates.push_back(first);
        for (int c : children_[head]) {
          if (rows_[c].deprel != "conj" || !mention_of_.count(c) || clause_head(c)) continue;
          ELS_ASSIGN_OR_RETURN(more, Relate(clause.subject, mention_of_[c], RelationRole::kPredicate));
          clause.predicates.push_back(more);
        }
      }
      tree_.clauses.push_back(clause);
    }
    return Status::Ok();
  }

  Status Instruction(int verb) {
    tree_.kind = UtteranceKind::kInstruction;
    tree_.verb = std::string(LookUp(rows_[verb].form)->meaning);
    const int obj = Child(verb, "obj"), obl = Child(verb, "obl");
    const bool pick = PicksUp(tree_.verb);
    if (pick && obj >= 0 && mention_of_.count(obj) && obl < 0) {
      tree_.target = mention_of_[obj];
      return Status::Ok();
    }
    if (obj < 0 || obl < 0 || !mention_of_.count(obj) || !mention_of_.count(obl))
      return Error(verb, pick ? "\"" + tree_.verb + "\" needs a noun as obj and no obl"
                              : "an instruction's verb needs a noun as obj and one as obl");
    tree_.target = mention_of_[obj];
    ELS_ASSIGN_OR_RETURN(goal, Relate(tree_.target, mention_of_[obl], RelationRole::kGoal));
    tree_.goal = goal;
    return Status::Ok();
  }

  // Every noun phrase hangs from the structure exactly once, without cycles.
  Status Connected() {
    std::vector<int> uses(tree_.mentions.size(), 0);
    for (const Clause& c : tree_.clauses) ++uses[c.subject];
    if (tree_.kind == UtteranceKind::kInstruction) ++uses[tree_.target];
    for (const Relation& r : tree_.relations) ++uses[r.object];
    for (size_t m = 0; m < uses.size(); ++m)
      if (uses[m] != 1)
        return Error(tree_.mentions[m].noun, Quote(rows_[tree_.mentions[m].noun].form) +
                                                 (uses[m] ? " is attached twice" : " is not attached to the sentence"));
    std::vector<int> reached(tree_.mentions.size(), 0);
    std::vector<int> stack;
    for (const Clause& c : tree_.clauses) stack.push_back(c.subject);
    if (tree_.kind == UtteranceKind::kInstruction) stack.push_back(tree_.target);
    while (!stack.empty()) {
      const int m = stack.back();
      stack.pop_back();
      if (reached[m]++) continue;
      for (int r : tree_.mentions[m].modifiers) stack.push_back(tree_.relations[r].object);
      for (const Relation& r : tree_.relations)
        if (r.subject == m && r.role != RelationRole::kModifier) stack.push_back(r.object);
    }
    for (size_t m = 0; m < reached.size(); ++m)
      if (!reached[m]) return Error(tree_.mentions[m].noun, "HEAD links form a cycle");
    return Status::Ok();
  }

  // Objects from MISC Object=N when every noun has one, else resolved.
  Status Objects() {
    bool all = true;
    for (const Mention& m : tree_.mentions) all = all && rows_[m.noun].object >= 0;
    std::string text;
    for (const Row& r : rows_) text += (text.empty() ? "" : " ") + r.form;
    if (!all) return ResolveObjects(tree_, tree_.kind == UtteranceKind::kDescription, text);
    tree_.objects.clear();
    for (size_t i = 0; i < tree_.mentions.size(); ++i) {
      const int id = rows_[tree_.mentions[i].noun].object;
      if (id > static_cast<int>(tree_.objects.size())) return Error(tree_.mentions[i].noun, "Object= numbers must count up from 1");
      if (id == static_cast<int>(tree_.objects.size())) tree_.objects.emplace_back();
      tree_.mentions[i].object = id;
      ObjectEntry& o = tree_.objects[id];
      o.mentions.push_back(static_cast<int>(i));
      tree_.mentions[i].outside = tree_.mentions[i].pronoun && o.mentions.size() == 1;
      if (auto conflict = o.attributes.Absorb(tree_.mentions[i].attributes))
        return Error(tree_.mentions[i].noun, "object " + std::to_string(id + 1) + " is " + conflict->first +
                                                 " in one mention and " + conflict->second + " in another");
    }
    return Status::Ok();
  }

  std::vector<Row> rows_;
  std::vector<std::vector<int>> children_;
  std::map<int, int> mention_of_;  // noun word -> mention
  DependencyTree tree_;
};

}  // namespace

std::string TreeToConllu(const DependencyTree& tree, std::string_view text) {
  std::ostringstream out;
  std::string one_line(text);
  for (char& c : one_line)
    if (c == '\n' || c == '\r') c = ' ';
  out << "# text = " << one_line << "\n";
  std::vector<int> object_of(tree.words.size(), -1);
  for (const Mention& m : tree.mentions) object_of[m.noun] = m.object;
  for (size_t i = 0; i < tree.words.size(); ++i) {
    const Word& w = tree.words[i];
    std::optional<Lexeme> lexeme = LookUp(w.form);
    const std::string lemma = lexeme ? std::string(lexeme->meaning) : w.form;
    out << i + 1 << '\t' << w.form << '\t' << lemma << '\t' << w.upos << "\t_\t_\t" << w.head + 1 << '\t' << w.deprel
        << "\t_\t" << (object_of[i] >= 0 ? "Object=" + std::to_string(object_of[i] + 1) : "_") << "\n";
  }
  return out.str();
}

StatusOr<DependencyTree> TreeFromConllu(std::string_view conllu) {
  std::vector<Row> rows;
  int line_number = 0;
  for (const std::string& raw : Split(conllu, '\n')) {
    ++line_number;
    std::string line = raw;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (!rows.empty()) break;  // one sentence
      continue;
    }
    if (line[0] == '#') continue;
    const std::vector<std::string> f = Split(line, '\t');
    const std::string where = "CoNLL-U line " + std::to_string(line_number) + ": ";
    if (f.size() != 10) {
      const bool spaced = f.size() == 1 && std::count(line.begin(), line.end(), ' ') >= 9;
      return InvalidArgument(where + "expected 10 tab-separated fields, got " + std::to_string(f.size()) +
                             (spaced ? " (its fields are separated by spaces; CoNLL-U takes tabs)" : ""));
    }
    if (f[0].find_first_of("-.") != std::string::npos) continue;  // multi-word tokens, empty nodes
    if (f[0] != std::to_string(rows.size() + 1))
      return InvalidArgument(where + "expected word ID " + std::to_string(rows.size() + 1) + ", got " + Quote(f[0]));
    int head = -1;
    try {
      head = std::stoi(f[6]) - 1;
    } catch (...) {
      return InvalidArgument(where + "HEAD must be a number, got " + Quote(f[6]));
    }
    if (head < -1 || head >= 16 * kMaxMentions) return InvalidArgument(where + "HEAD out of range: " + f[6]);
    int object = -1;
    if (f[9].starts_with("Object=")) {
      try {
        object = std::stoi(f[9].substr(7)) - 1;
      } catch (...) {
        return InvalidArgument(where + "Object= must be a number");
      }
      if (object < 0 || object >= kMaxMentions) return InvalidArgument(where + "Object= out of range");
    }
    std::string form = f[1];
    for (char& c : form) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    rows.push_back({form, f[3], f[7], head, object, line_number});
    if (rows.size() > 16 * static_cast<size_t>(kMaxMentions)) return InvalidArgument(where + "sentence too long");
  }
  if (rows.empty()) return Status(StatusCode::kIncomplete, "CoNLL-U: no words");
  for (const Row& r : rows)
    if (r.head >= static_cast<int>(rows.size()))
      return InvalidArgument("CoNLL-U line " + std::to_string(r.line) + ": HEAD " + std::to_string(r.head + 1) +
                             " is past the last word");
  return Builder(std::move(rows)).Build();
}

bool LooksLikeConllu(std::string_view text) {
  // A comment ("# text = ..."), a tab, or lines that each start with a word
  // number: CoNLL-U, even when its columns are wrong (TreeFromConllu says
  // how). An utterance has none of these.
  size_t numbered = 0, lines = 0;
  for (const std::string& line : Split(text, '\n')) {
    if (line.empty()) continue;
    if (line[0] == '#' || line.find('\t') != std::string::npos) return true;
    ++lines;
    numbered += line[0] >= '1' && line[0] <= '9';
  }
  return lines > 1 && numbered == lines;
}

}  // namespace els
