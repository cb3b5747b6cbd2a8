#include "lang/tree_text.h"

#include <cctype>

#include "lang/lexicon.h"
#include "lang/noun_phrase.h"
#include "lang/parser.h"
#include "lang/base/quote.h"
#include "lang/base/suggest.h"

namespace els {
namespace {

void WriteNp(const DependencyTree& t, int mention, std::string& out);

void WriteRelation(const DependencyTree& t, int relation, std::string& out) {
  const Relation& r = t.relations[relation];
  out += std::string(" (") + (r.alternative ? "or " : "") + r.name + " ";
  WriteNp(t, r.object, out);
  out += ")";
}

void WriteNp(const DependencyTree& t, int mention, std::string& out) {
  const Mention& m = t.mentions[mention];
  out += "(np " + std::to_string(m.object + 1);
  for (int w : m.words) out += " " + t.words[w].form;
  for (int r : m.modifiers) WriteRelation(t, r, out);
  out += ")";
}

// A clause's lead as canonical text writes it: "there", "find", "look".
std::string LeadOf(const DependencyTree& t, const Clause& c) { return c.lead.empty() ? "" : t.words[c.lead[0]].form; }

// Reads the canonical form into a tree, words in surface order.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  StatusOr<DependencyTree> Read() {
    ELS_RETURN_IF_ERROR(Open());
    ELS_ASSIGN_OR_RETURN(kind, Atom("the kind: description, refexp or instruction"));
    if (kind == "description") {
      tree_.kind = UtteranceKind::kDescription;
      while (Peek() == '(') {
        const size_t save = pos_;
        ELS_RETURN_IF_ERROR(Open());
        ELS_ASSIGN_OR_RETURN(head, Atom("\"is\", \"there\" or \"np\""));
        Clause clause;
        if (head == "there") {
          clause.lead = {Emit("there", column_of_last_), Emit("is", column_of_last_)};
          ELS_ASSIGN_OR_RETURN(subject, Np());
          clause.subject = subject;
          ELS_RETURN_IF_ERROR(Close());
        } else if (head == "is") {
          ELS_ASSIGN_OR_RETURN(subject, Np());
          clause.subject = subject;
          clause.copula = Emit("is", column_of_last_);
          while (Peek() == '(') {
            ELS_ASSIGN_OR_RETURN(r, Related(subject, RelationRole::kPredicate));
            clause.predicates.push_back(r);
          }
          if (clause.predicates.empty()) return Error("a clause with \"is\" needs a relation");
          ELS_RETURN_IF_ERROR(Close());
        } else if (head == "np") {
          pos_ = save;
          ELS_ASSIGN_OR_RETURN(subject, Np());
          clause.subject = subject;
        } else {
          return AtomError("expected \"is\", \"there\" or \"np\", got " + Quote(head));
        }
        tree_.clauses.push_back(clause);
      }
      if (tree_.clauses.empty()) return Error("a description needs a clause");
    } else if (kind == "refexp") {
      tree_.kind = UtteranceKind::kReferringExpression;
      // Topics: (find NP) or (look NP), then the referent's NP.
      while (true) {
        const size_t save = pos_;
        ELS_RETURN_IF_ERROR(Open());
        ELS_ASSIGN_OR_RETURN(head, Atom("\"np\", \"find\" or \"look\""));
        Clause clause;
        if (head == "find" || head == "look") {
          clause.lead.push_back(Emit(head, column_of_last_));
          if (head == "look") clause.lead.push_back(Emit("at", column_of_last_));
          ELS_ASSIGN_OR_RETURN(topic, Np());
          clause.subject = topic;
          ELS_RETURN_IF_ERROR(Close());
          Emit(";", column_of_last_);
          tree_.clauses.push_back(clause);
          continue;
        }
        if (head != "np") return AtomError("expected \"np\", \"find\" or \"look\", got " + Quote(head));
        pos_ = save;
        ELS_ASSIGN_OR_RETURN(target, Np());
        tree_.target = target;
        clause.subject = target;
        tree_.clauses.push_back(clause);
        break;
      }
    } else if (kind == "instruction") {
      tree_.kind = UtteranceKind::kInstruction;
      ELS_ASSIGN_OR_RETURN(verb, Atom("a verb: put, place, move, set or pick"));
      std::optional<Lexeme> lexeme = LookUp(verb);
      if (!lexeme || lexeme->word_class != WordClass::kVerb)
        return AtomError("expected put, place, move, set or pick, got " + Quote(verb));
      tree_.verb = verb;
      Emit(verb, column_of_last_);
      ELS_ASSIGN_OR_RETURN(target, Np());
      tree_.target = target;
      if (!PicksUp(verb)) {
        ELS_ASSIGN_OR_RETURN(goal, Related(target, RelationRole::kGoal));
        tree_.goal = goal;
      }
    } else {
      return AtomError("expected description, refexp or instruction, got " + Quote(kind));
    }
    ELS_RETURN_IF_ERROR(Close());
    SkipSpace();
    if (pos_ < text_.size()) return Error("unexpected text after the tree");
    ELS_RETURN_IF_ERROR(CheckObjects());
    AssignDependencies(tree_);
    return std::move(tree_);
  }

 private:
  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  char Peek() {
    SkipSpace();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  int Column() const { return static_cast<int>(pos_) + 1; }
  Status Error(std::string_view message) const {
    return pos_ >= text_.size() ? Status(StatusCode::kIncomplete, PointAt(text_, Column(), message))
                                : InvalidArgument(PointAt(text_, Column(), message));
  }
  // An error about the atom just read.
  Status AtomError(std::string_view message) const {
    return InvalidArgument(PointAt(text_, column_of_last_, message));
  }
  Status Open() {
    if (Peek() != '(') return Error("expected \"(\"");
    ++pos_;
    return Status::Ok();
  }
  Status Close() {
    if (Peek() != ')') return Error("expected \")\"");
    ++pos_;
    return Status::Ok();
  }
  StatusOr<std::string> Atom(std::string_view what) {
    SkipSpace();
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != ')' &&
           (text_[pos_] != '(' || (pos_ > start && text_.substr(pos_, 3) == "(s)")))
      pos_ += text_[pos_] == '(' ? 3 : 1;
    if (pos_ == start) return Error("expected " + std::string(what));
    column_of_last_ = static_cast<int>(start) + 1;
    return std::string(text_.substr(start, pos_ - start));
  }
  int Emit(const std::string& form, int column) {
    Word w;
    w.form = form;
    w.column = column;
    tree_.words.push_back(std::move(w));
    return static_cast<int>(tree_.words.size()) - 1;
  }

  // (np ID det adj* noun relation*)
  StatusOr<int> Np() {
    if (static_cast<int>(tree_.mentions.size()) >= kMaxMentions) return Error("too many noun phrases");
    ELS_RETURN_IF_ERROR(Open());
    ELS_ASSIGN_OR_RETURN(np, Atom("\"np\""));
    if (np != "np") return AtomError("expected \"np\", got " + Quote(np));
    ELS_ASSIGN_OR_RETURN(id_text, Atom("the object's number"));
    int id = id_text.size() <= 4 ? 0 : -1;
    for (char c : id_text)
      if (id >= 0) id = std::isdigit(static_cast<unsigned char>(c)) ? id * 10 + (c - '0') : -1;
    if (id < 1) return AtomError("expected the object's number (1, 2, ...), got " + Quote(id_text));
    if (id > static_cast<int>(tree_.objects.size()) + 1)
      return AtomError("objects are numbered in order of first mention: expected at most " +
                   std::to_string(tree_.objects.size() + 1) + ", got " + std::to_string(id));
    Mention m;
    std::vector<std::string> forms;
    std::vector<int> columns;
    while (Peek() != '(' && Peek() != ')' && Peek() != '\0') {
      ELS_ASSIGN_OR_RETURN(word, Atom("a word"));
      if (!LookUp(word)) return AtomError("unknown word " + Quote(word) + DidYouMean(word, KnownWords()));
      forms.push_back(word);
      columns.push_back(column_of_last_);
    }
    if (forms.empty()) return Error("expected the noun phrase's words");
    const int first = static_cast<int>(tree_.words.size());
    const NounPhraseRead read = ReadNounPhrase(forms, first, m);
    if (!read.error.empty() || read.taken != forms.size()) {
      const size_t at = std::min(read.error.empty() ? read.taken : read.error_at, forms.size() - 1);
      const std::string message = read.error.empty() ? "the noun ends the noun phrase, got " + Quote(forms[at]) + " after it"
                                  : read.expected ? "expected " + read.error : read.error;
      return InvalidArgument(PointAt(text_, columns[at], message));
    }
    for (size_t k = 0; k < forms.size(); ++k) Emit(forms[k], columns[k]);
    m.object = id - 1;
    if (m.object == static_cast<int>(tree_.objects.size())) tree_.objects.emplace_back();
    tree_.mentions.push_back(std::move(m));
    const int mention = static_cast<int>(tree_.mentions.size()) - 1;
    tree_.objects[id - 1].mentions.push_back(mention);
    tree_.mentions[mention].outside = tree_.mentions[mention].pronoun && tree_.objects[id - 1].mentions.size() == 1;
    while (Peek() == '(') {
      ELS_ASSIGN_OR_RETURN(r, Related(mention, RelationRole::kModifier));
      tree_.mentions[mention].modifiers.push_back(r);
    }
    ELS_RETURN_IF_ERROR(Close());
    return mention;
  }

  // (RELATION np)
  StatusOr<int> Related(int subject, RelationRole role) {
    ELS_RETURN_IF_ERROR(Open());
    ELS_ASSIGN_OR_RETURN(first, Atom("a relation"));
    Relation r;
    std::string name = first;
    if (first == "or" && role == RelationRole::kModifier) {
      r.alternative = true;
      Emit("or", column_of_last_);
      ELS_ASSIGN_OR_RETURN(after, Atom("a relation"));
      name = after;
    }
    bool known = false;
    for (const std::string& n : TreeRelationNames()) known = known || n == name;
    if (!known) return AtomError("unknown relation " + Quote(name) + DidYouMean(name, TreeRelationNames()));
    if (role != RelationRole::kModifier && !LearnedRelation(name))
      return AtomError(Quote(name) + " is not a place: only a modifier can say it");
    r.name = name;
    r.subject = subject;
    r.role = role;
    if (name != "is") {
      // The words els writes for it, so that CoNLL-U can say them.
      std::string_view phrase = RelationPhrase(name);
      while (!phrase.empty()) {
        const size_t space = phrase.find(' ');
        r.words.push_back(Emit(std::string(phrase.substr(0, space)), column_of_last_));
        phrase = space == std::string_view::npos ? "" : phrase.substr(space + 1);
      }
    }
    ELS_ASSIGN_OR_RETURN(object, Np());
    r.object = object;
    ELS_RETURN_IF_ERROR(Close());
    tree_.relations.push_back(std::move(r));
    return static_cast<int>(tree_.relations.size()) - 1;
  }

  // Every mention of an object must agree with the others.
  Status CheckObjects() {
    for (size_t o = 0; o < tree_.objects.size(); ++o) {
      Attributes& a = tree_.objects[o].attributes;
      for (int mi : tree_.objects[o].mentions) {
        if (auto conflict = a.Absorb(tree_.mentions[mi].attributes)) {
          const int column = tree_.words[tree_.mentions[mi].words[0]].column;
          return InvalidArgument(PointAt(text_, column, "object " + std::to_string(o + 1) + " is " + conflict->first +
                                                            " in one mention and " + conflict->second + " in another"));
        }
      }
    }
    return Status::Ok();
  }

  std::string_view text_;
  size_t pos_ = 0;
  int column_of_last_ = 0;
  DependencyTree tree_;
};

}  // namespace

std::string TreeToText(const DependencyTree& t) {
  std::string out;
  switch (t.kind) {
    case UtteranceKind::kDescription:
      out = "(description";
      for (const Clause& c : t.clauses) {
        out += "\n  ";
        if (c.copula < 0) {
          const bool there = LeadOf(t, c) == "there";
          if (there) out += "(there ";
          WriteNp(t, c.subject, out);
          if (there) out += ")";
          continue;
        }
        out += "(is ";
        WriteNp(t, c.subject, out);
        for (int r : c.predicates) WriteRelation(t, r, out);
        out += ")";
      }
      return out + ")";
    case UtteranceKind::kReferringExpression:
      out = "(refexp ";
      for (const Clause& c : t.clauses) {
        if (c.subject == t.target) continue;
        out.append("(").append(LeadOf(t, c)).append(" ");
        WriteNp(t, c.subject, out);
        out += ") ";
      }
      WriteNp(t, t.target, out);
      return out + ")";
    case UtteranceKind::kInstruction:
      out = "(instruction " + t.verb + " ";
      WriteNp(t, t.target, out);
      if (t.goal >= 0) WriteRelation(t, t.goal, out);
      return out + ")";
  }
  return out;
}

StatusOr<DependencyTree> TreeFromText(std::string_view text) { return Reader(text).Read(); }

bool LooksLikeTreeText(std::string_view text) {
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) return c == '(';
  return false;
}

}  // namespace els
