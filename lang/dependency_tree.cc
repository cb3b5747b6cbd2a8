#include "lang/dependency_tree.h"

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
    for (int w : m.words) {
      if (w == m.noun) continue;
      const bool det = w == m.words[0];
      Set(t, w, m.noun, det ? "det" : "amod", det ? "DET" : "ADJ");
    }
    t.words[m.noun].upos = "NOUN";
  }
  for (const Relation& r : t.relations) {
    Set(t, r.words[0], noun(r.object), "case", "ADP");
    for (size_t k = 1; k < r.words.size(); ++k) Set(t, r.words[k], r.words[0], "fixed", "ADP");
    if (r.role == RelationRole::kModifier) Set(t, noun(r.object), noun(r.subject), "nmod", "NOUN");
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
      Set(t, noun(t.target), root, "obj", "NOUN");
      Set(t, noun(t.relations[t.goal].object), root, "obl", "NOUN");
    }
  } else {
    for (const Clause& c : t.clauses) {
      int head = noun(c.subject);
      if (c.copula >= 0 && !c.predicates.empty()) {
        head = noun(t.relations[c.predicates[0]].object);
        Set(t, noun(c.subject), head, "nsubj", "NOUN");
        Set(t, c.copula, head, "cop", "AUX");
        for (size_t k = 1; k < c.predicates.size(); ++k)
          Set(t, noun(t.relations[c.predicates[k]].object), head, "conj", "NOUN");
      }
      if (root < 0) {
        root = head;
        Set(t, head, -1, "root", "NOUN");
      } else {
        Set(t, head, root, "conj", "NOUN");
      }
    }
  }
  // Conjunctions and punctuation: with the next conjunct, or the root.
  for (size_t w = 0; w < t.words.size(); ++w) {
    if (t.words[w].head != kUnset) continue;
    int head = root;
    for (size_t n = w + 1; n < t.words.size(); ++n) {
      const std::string& d = t.words[n].deprel;
      if (t.words[n].head != kUnset && (d == "conj" || d == "nmod" || d == "obl")) {
        head = static_cast<int>(n);
        break;
      }
    }
    const bool cc = t.words[w].form == "and";
    Set(t, static_cast<int>(w), head, cc ? "cc" : "punct", cc ? "CCONJ" : "PUNCT");
  }
}

}  // namespace els
