#include "lang/dependency_tree.h"

#include <algorithm>

#include "lang/lexicon.h"

namespace els {

std::string_view Name(UtteranceKind kind) {
  switch (kind) {
    case UtteranceKind::kDescription: return "description";
    case UtteranceKind::kReferringExpression: return "refexp";
    case UtteranceKind::kInstruction: return "instruction";
  }
  return "description";
}

std::string Attributes::Describe() const {
  std::string s;
  for (const std::string* a : {&size, &color, &material})
    if (!a->empty()) s += *a + " ";
  return s + (shape.empty() ? "object" : shape);
}

std::optional<std::pair<std::string, std::string>> Attributes::Absorb(const Attributes& other) {
  std::optional<std::pair<std::string, std::string>> conflict;
  for (auto [mine, theirs] : {std::pair{&shape, &other.shape}, {&color, &other.color}, {&size, &other.size},
                              {&material, &other.material}}) {
    if (mine->empty()) {
      *mine = *theirs;
    } else if (!theirs->empty() && *mine != *theirs && !conflict) {
      conflict.emplace(*mine, *theirs);
    }
  }
  return conflict;
}

StatusOr<DependencyTree> StatedScene(const DependencyTree& tree) {
  DependencyTree scene = tree;
  for (size_t m = 0; m < tree.mentions.size(); ++m) {
    const Mention& mention = tree.mentions[m];
    const std::string phrase = "\"" + PhraseText(tree, static_cast<int>(m)) + "\"";
    if (mention.count > 1 || (mention.plural && !mention.pronoun))
      return InvalidArgument(phrase + ": a set is not drawn yet; name each object (\"a red cube ..., a red cube ...\")");
    if (mention.ordinal > 0) return InvalidArgument(phrase + ": an ordinal picks from a scene; it does not state one");
    if (mention.outside) return InvalidArgument(phrase + " refers to nothing before it in the description");
  }
  for (Relation& r : scene.relations) {
    const std::optional<std::pair<std::string_view, bool>> learned = LearnedRelation(r.name);
    if (!learned)
      return InvalidArgument("\"" + std::string(RelationPhrase(r.name)) + "\" compares objects; a description draws only " +
                             "where they are");
    if (r.alternative) return InvalidArgument("\"or\": a description draws one scene, not alternatives");
    r.name = learned->first;
    if (learned->second) std::swap(r.subject, r.object);
  }
  return scene;
}

bool NamesOne(const DependencyTree& tree, int mention) {
  const Mention& m = tree.mentions[mention];
  if (m.pronoun || m.count > 0 || (m.plural && m.ordinal == 0)) return false;
  if (m.ordinal > 0) return true;
  for (size_t c = 0; c + 1 < tree.clauses.size(); ++c)
    if (tree.clauses[c].subject == mention) return true;
  const std::optional<Lexeme> first = LookUp(tree.words[m.words[0]].form);
  return m.definite && !(first && first->word_class == WordClass::kDeterminer && first->meaning == "any");
}

bool SaysItFromBefore(const DependencyTree& tree) {
  return std::any_of(tree.mentions.begin(), tree.mentions.end(), [](const Mention& m) { return m.outside; });
}

std::string PhraseText(const DependencyTree& t, int mention) {
  std::string s;
  for (int w : t.mentions[mention].words) s += (s.empty() ? "" : " ") + t.words[w].form;
  return s;
}

namespace {

void Set(DependencyTree& t, int word, int head, const char* deprel, const char* upos) {
  t.words[word].head = head;
  t.words[word].deprel = deprel;
  t.words[word].upos = upos;
}

}  // namespace

void AssignDependencies(DependencyTree& t) {
  constexpr int kUnset = -2;
  for (Word& w : t.words) w.head = kUnset;
  auto noun = [&](int mention) { return t.mentions[mention].noun; };
  for (const Mention& m : t.mentions) {
    const int side = m.words.back() > m.noun ? m.words.back() : -1;  // "from the left"
    int ordinal = -1;
    bool tail = false;  // within "one of the" after the ordinal
    for (int w : m.words) {
      if (w == m.noun) continue;
      const std::optional<Lexeme> l = LookUp(t.words[w].form);
      const WordClass c = l ? l->word_class : WordClass::kDeterminer;
      const std::string& form = t.words[w].form;
      if (w > m.noun) {
        if (w == side) Set(t, w, m.noun, "nmod", "NOUN");
        else Set(t, w, side, form == "the" ? "det" : "case", form == "the" ? "DET" : "ADP");
      } else if (c == WordClass::kOrdinal) {
        Set(t, w, m.noun, "amod", "ADJ");
        ordinal = w, tail = true;
      } else if (tail && (form == "one" || form == "of" || form == "the")) {
        Set(t, w, ordinal, "fixed", form == "one" ? "NUM" : form == "of" ? "ADP" : "DET");
      } else {
        tail = false;
        if (c == WordClass::kNumber) Set(t, w, m.noun, "nummod", "NUM");
        else if (c == WordClass::kDeterminer || c == WordClass::kRelative) Set(t, w, m.noun, "det", "DET");
        else Set(t, w, m.noun, "amod", "ADJ");
      }
    }
    t.words[m.noun].upos = m.pronoun ? "PRON" : "NOUN";
  }
  for (size_t ri = 0; ri < t.relations.size(); ++ri) {
    const Relation& r = t.relations[ri];
    if (!r.words.empty()) {
      Set(t, r.words[0], noun(r.object), "case", "ADP");
      for (size_t k = 1; k < r.words.size(); ++k) Set(t, r.words[k], r.words[0], "fixed", "ADP");
    }
    for (int w : r.clause_words) {
      const WordClass c = LookUp(t.words[w].form)->word_class;
      if (c == WordClass::kRelative) Set(t, w, noun(r.object), "nsubj", "PRON");
      else if (c == WordClass::kCopula) Set(t, w, noun(r.object), "cop", "AUX");
      else Set(t, w, noun(r.object), "cc:preconj", "CCONJ");
    }
    if (r.role != RelationRole::kModifier) continue;
    const std::vector<int>& mods = t.mentions[r.subject].modifiers;
    const auto at = std::find(mods.begin(), mods.end(), static_cast<int>(ri));
    if (r.conjunct && at != mods.begin() && at != mods.end()) {
      Set(t, noun(r.object), noun(t.relations[*(at - 1)].object), "conj", "NOUN");
    } else {
      const bool clause = r.name == "is" || !r.clause_words.empty();
      Set(t, noun(r.object), noun(r.subject), clause ? "acl:relcl" : "nmod", "NOUN");
    }
    t.words[noun(r.object)].upos = t.mentions[r.object].pronoun ? "PRON" : "NOUN";
  }
  int root = -1;
  if (t.kind == UtteranceKind::kInstruction) {
    for (size_t w = 0; w < t.words.size(); ++w)
      if (t.words[w].head == kUnset && t.words[w].form == t.verb) {
        root = static_cast<int>(w);
        break;
      }
    if (root >= 0) {
      Set(t, root, -1, "root", "VERB");
      Set(t, noun(t.target), root, "obj", t.mentions[t.target].pronoun ? "PRON" : "NOUN");
      if (t.goal >= 0) Set(t, noun(t.relations[t.goal].object), root, "obl", "NOUN");
      for (size_t w = 0; w < t.words.size(); ++w)
        if (t.words[w].head == kUnset && (t.words[w].form == "up" || t.words[w].form == "down"))
          Set(t, static_cast<int>(w), root, "compound:prt", "ADP");
    }
  } else {
    for (const Clause& c : t.clauses) {
      int head = noun(c.subject);
      const char* upos = t.mentions[c.subject].pronoun ? "PRON" : "NOUN";
      if (c.copula >= 0 && !c.predicates.empty()) {
        head = noun(t.relations[c.predicates[0]].object);
        Set(t, noun(c.subject), head, "nsubj", upos);
        Set(t, c.copula, head, "cop", "AUX");
        for (size_t k = 1; k < c.predicates.size(); ++k)
          Set(t, noun(t.relations[c.predicates[k]].object), head, "conj", "NOUN");
        upos = "NOUN";
      }
      for (int w : c.lead) {
        const WordClass wc = LookUp(t.words[w].form)->word_class;
        Set(t, w, head, "mark", wc == WordClass::kCopula ? "AUX" : wc == WordClass::kThere ? "PRON" : t.words[w].form == "at" ? "ADP" : "VERB");
      }
      if (root < 0) {
        root = head;
        Set(t, head, -1, "root", upos);
      } else {
        Set(t, head, root, "conj", upos);
      }
    }
  }
  // Conjunctions and punctuation: with the next conjunct, or the root.
  for (size_t w = 0; w < t.words.size(); ++w) {
    if (t.words[w].head != kUnset) continue;
    int head = root;
    for (size_t n = w + 1; n < t.words.size(); ++n) {
      const std::string& d = t.words[n].deprel;
      if (t.words[n].head != kUnset && (d == "conj" || d == "nmod" || d == "obl" || d == "acl:relcl")) {
        head = static_cast<int>(n);
        break;
      }
    }
    const bool cc = t.words[w].form == "and" || t.words[w].form == "or";
    Set(t, static_cast<int>(w), head, cc ? "cc" : "punct", cc ? "CCONJ" : "PUNCT");
  }
}

}  // namespace els
