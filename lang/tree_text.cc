#include "lang/tree_text.h"

#include <cctype>

#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/base/quote.h"
#include "lang/base/suggest.h"

namespace els {
namespace {

void WriteNp(const DependencyTree& t, int mention, std::string& out) {
  const Mention& m = t.mentions[mention];
  out += "(np " + std::to_string(m.object + 1);
  for (int w : m.words) out += " " + t.words[w].form;
  for (int r : m.modifiers) {
    out += " (" + t.relations[r].name + " ";
    WriteNp(t, t.relations[r].object, out);
    out += ")";
  }
  out += ")";
}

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
        ELS_ASSIGN_OR_RETURN(head, Atom("\"is\" or \"np\""));
        Clause clause;
        if (head == "is") {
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
          return AtomError("expected \"is\" or \"np\", got " + Quote(head));
        }
        tree_.clauses.push_back(clause);
      }
      if (tree_.clauses.empty()) return Error("a description needs a clause");
    } else if (kind == "refexp") {
      tree_.kind = UtteranceKind::kReferringExpression;
      ELS_ASSIGN_OR_RETURN(target, Np());
      tree_.target = target;
      tree_.clauses.push_back(Clause{target, -1, {}});
    } else if (kind == "instruction") {
      tree_.kind = UtteranceKind::kInstruction;
      ELS_ASSIGN_OR_RETURN(verb, Atom("a verb: put, place, move or set"));
      std::optional<Lexeme> lexeme = LookUp(verb);
      if (!lexeme || lexeme->word_class != WordClass::kVerb) return AtomError("expected put, place, move or set, got " + Quote(verb));
      tree_.verb = verb;
      Emit(verb, column_of_last_);
      ELS_ASSIGN_OR_RETURN(target, Np());
      tree_.target = target;
      ELS_ASSIGN_OR_RETURN(goal, Related(target, RelationRole::kGoal));
      tree_.goal = goal;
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
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '(' &&
           text_[pos_] != ')')
      ++pos_;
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
    while (Peek() != '(' && Peek() != ')' && Peek() != '\0') {
      ELS_ASSIGN_OR_RETURN(word, Atom("a word"));
      std::optional<Lexeme> lexeme = LookUp(word);
      if (!lexeme) return AtomError("unknown word " + Quote(word) + DidYouMean(word, KnownWords()));
      const WordClass c = lexeme->word_class;
      const bool first = m.words.empty();
      if (first != (c == WordClass::kDeterminer)) return AtomError("a noun phrase starts with its determiner, once");
      if (m.noun >= 0) return AtomError("the noun ends the noun phrase, got " + Quote(word) + " after it");
      std::string* slot = c == WordClass::kColor ? &m.attributes.color : c == WordClass::kSize ? &m.attributes.size
                         : c == WordClass::kMaterial ? &m.attributes.material : nullptr;
      const int w = Emit(word, column_of_last_);
      m.words.push_back(w);
      if (c == WordClass::kDeterminer) {
        m.definite = lexeme->meaning == "the";
      } else if (slot != nullptr) {
        *slot = lexeme->meaning;
      } else if (c == WordClass::kNoun) {
        m.noun = w;
        m.attributes.shape = lexeme->meaning == "object" ? "" : std::string(lexeme->meaning);
      } else {
        return AtomError("expected a determiner, adjective or noun, got " + Quote(word));
      }
    }
    if (m.noun < 0) return Error("expected a noun to end the noun phrase");
    m.object = id - 1;
    if (m.object == static_cast<int>(tree_.objects.size())) tree_.objects.emplace_back();
    tree_.mentions.push_back(std::move(m));
    const int mention = static_cast<int>(tree_.mentions.size()) - 1;
    tree_.objects[id - 1].mentions.push_back(mention);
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
    ELS_ASSIGN_OR_RETURN(name, Atom("a relation"));
    bool known = false;
    for (const std::string& n : RelationNames()) known = known || n == name;
    if (!known) return AtomError("unknown relation " + Quote(name) + DidYouMean(name, RelationNames()));
    Relation r;
    r.name = name;
    r.subject = subject;
    r.role = role;
    r.words.push_back(Emit(name, column_of_last_));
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
          WriteNp(t, c.subject, out);
          continue;
        }
        out += "(is ";
        WriteNp(t, c.subject, out);
        for (int r : c.predicates) {
          out += " (" + t.relations[r].name + " ";
          WriteNp(t, t.relations[r].object, out);
          out += ")";
        }
        out += ")";
      }
      return out + ")";
    case UtteranceKind::kReferringExpression:
      out = "(refexp ";
      WriteNp(t, t.target, out);
      return out + ")";
    case UtteranceKind::kInstruction:
      out = "(instruction " + t.verb + " ";
      WriteNp(t, t.target, out);
      out += " (" + t.relations[t.goal].name + " ";
      WriteNp(t, t.relations[t.goal].object, out);
      return out + "))";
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
