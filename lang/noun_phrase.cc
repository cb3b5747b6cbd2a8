#include "lang/noun_phrase.h"

#include "lang/base/quote.h"
#include "lang/lexicon.h"

namespace els {
namespace {

bool Is(std::span<const std::string> forms, size_t i, WordClass c) {
  if (i >= forms.size()) return false;
  const std::optional<Lexeme> l = LookUp(forms[i]);
  return l && l->word_class == c;
}

bool IsWord(std::span<const std::string> forms, size_t i, std::string_view word) {
  return i < forms.size() && forms[i] == word;
}

}  // namespace

std::string_view OrdinalSide(std::string_view word) {
  if (word == "left" || word == "right" || word == "front" || word == "behind") return word;
  if (word == "back") return "behind";
  return "";
}

bool StartsNounPhrase(std::span<const std::string> forms) {
  if (forms.empty()) return false;
  const std::optional<Lexeme> l = LookUp(forms[0]);
  if (!l) return false;
  switch (l->word_class) {
    case WordClass::kDeterminer: case WordClass::kOther: case WordClass::kOrdinal: case WordClass::kNumber:
    case WordClass::kPronoun: case WordClass::kColor: case WordClass::kSize: case WordClass::kMaterial:
    case WordClass::kNoun:
      return true;
    case WordClass::kRelative:
      return IsWord(forms, 1, "one");  // "that one"
    default:
      return false;
  }
}

NounPhraseRead ReadNounPhrase(std::span<const std::string> forms, int first, Mention& m) {
  NounPhraseRead out;
  auto is = [&forms](size_t i, WordClass c) { return Is(forms, i, c); };
  size_t i = 0;
  auto take = [&] { m.words.push_back(first + static_cast<int>(i++)); };
  auto fail = [&](std::string message) {
    out.error_at = i;
    out.error = std::move(message);
    return out;
  };
  // Pronouns.
  if (is(0, WordClass::kPronoun) || (IsWord(forms, 0, "that") && IsWord(forms, 1, "one"))) {
    m.pronoun = m.definite = true;
    if (forms[0] == "that") take();
    m.plural = LookUp(forms[i])->plural;
    m.noun = first + static_cast<int>(i);
    take();
    out.taken = i;
    return out;
  }
  bool determined = false;
  if (is(i, WordClass::kDeterminer)) {
    const std::string_view d = LookUp(forms[i])->meaning;
    determined = true;
    m.definite = d == "the" || d == "both" || d == "any";
    if (d == "both") m.plural = true, m.count = 2;
    if (d == "any") m.plural = true;
    take();
  }
  if (is(i, WordClass::kOther)) {
    m.other = true;
    take();
  }
  bool last = false;  // "the last cube from the left" is the first from the right
  std::string_view most;  // "the leftmost cube"
  size_t ordinal_at = 0;
  if (is(i, WordClass::kOrdinal)) {
    ordinal_at = i;
    const std::string_view meaning = LookUp(forms[i])->meaning;
    last = meaning == "last";
    if (meaning.size() > 2 && meaning[1] == ' ') most = meaning.substr(2);
    m.ordinal = last ? 1 : std::stoi(std::string(meaning.substr(0, meaning.find(' '))));
    take();
    if (IsWord(forms, i, "one") && IsWord(forms, i + 1, "of")) take();
    if (IsWord(forms, i, "of")) {
      take();
      if (IsWord(forms, i, "the")) take();
    }
  }
  if (is(i, WordClass::kNumber) && !(m.ordinal && IsWord(forms, i, "one"))) {
    if (m.count > 0) return fail("a second number " + Quote(forms[i]) + " in one noun phrase");
    m.count = std::stoi(std::string(LookUp(forms[i])->meaning));
    if (m.count > 1) m.plural = true;
    take();
  }
  if (!determined) m.definite = m.count == 0;
  while (is(i, WordClass::kColor) || is(i, WordClass::kSize) || is(i, WordClass::kMaterial)) {
    const Lexeme l = *LookUp(forms[i]);
    const char* what = l.word_class == WordClass::kColor ? "colour" : l.word_class == WordClass::kSize ? "size" : "material";
    std::string& slot = l.word_class == WordClass::kColor  ? m.attributes.color
                        : l.word_class == WordClass::kSize ? m.attributes.size
                                                           : m.attributes.material;
    if (!slot.empty() && slot != l.meaning)
      return fail("a second " + std::string(what) + " " + Quote(forms[i]) + " in one noun phrase (already " +
                  Quote(slot) + ")");
    slot = l.meaning;
    take();
  }
  if (m.ordinal && IsWord(forms, i, "one")) {
    m.noun = first + static_cast<int>(i);  // "the second one from the left": any object
    take();
  } else if (is(i, WordClass::kNoun)) {
    const Lexeme l = *LookUp(forms[i]);
    m.attributes.shape = l.meaning == "object" ? "" : std::string(l.meaning);
    m.plural = m.plural || l.plural;
    m.noun = first + static_cast<int>(i);
    take();
  } else {
    out.expected = true;
    return fail("a noun (cube, sphere, cylinder, bowl, object or thing)");
  }
  // "from [the] left"; "on the left" after an ordinal (not "on the left of").
  const bool on = m.ordinal > 0 && IsWord(forms, i, "on") && IsWord(forms, i + 1, "the") &&
                  !IsWord(forms, i + 3, "of") && !IsWord(forms, i + 3, "side");
  if (IsWord(forms, i, "from") || on) {
    const size_t side = IsWord(forms, i + 1, "the") ? i + 2 : i + 1;
    if (side < forms.size() && !OrdinalSide(forms[side]).empty()) {
      m.from = OrdinalSide(forms[side]);
      while (i <= side) take();
    }
  }
  if (!most.empty()) {
    if (!m.from.empty() && m.from != most)
      return fail(Quote(forms[ordinal_at]) + " and \"from the " + m.from + "\" say two sides");
    m.from = most;
  }
  if (last) {
    const std::string side = m.from.empty() ? "left" : m.from;
    m.from = side == "left" ? "right" : side == "right" ? "left" : side == "front" ? "behind" : "front";
  }
  out.taken = i;
  return out;
}

}  // namespace els
