#include "lang/lexicon.h"

#include <algorithm>
#include <array>
#include <map>

namespace els {
namespace {

struct Entry {
  const char* word;
  WordClass word_class;
  const char* meaning;
};

constexpr Entry kEntries[] = {
    {"a", WordClass::kDeterminer, "a"},       {"an", WordClass::kDeterminer, "a"},
    {"the", WordClass::kDeterminer, "the"},
    {"gray", WordClass::kColor, "gray"},      {"grey", WordClass::kColor, "gray"},
    {"red", WordClass::kColor, "red"},        {"blue", WordClass::kColor, "blue"},
    {"green", WordClass::kColor, "green"},    {"brown", WordClass::kColor, "brown"},
    {"purple", WordClass::kColor, "purple"},  {"cyan", WordClass::kColor, "cyan"},
    {"yellow", WordClass::kColor, "yellow"},
    {"large", WordClass::kSize, "large"},     {"big", WordClass::kSize, "large"},
    {"small", WordClass::kSize, "small"},     {"tiny", WordClass::kSize, "small"},
    {"rubber", WordClass::kMaterial, "rubber"}, {"matte", WordClass::kMaterial, "rubber"},
    {"metal", WordClass::kMaterial, "metal"}, {"metallic", WordClass::kMaterial, "metal"},
    {"shiny", WordClass::kMaterial, "metal"},
    {"cube", WordClass::kNoun, "cube"},       {"cubes", WordClass::kNoun, "cube"},
    {"block", WordClass::kNoun, "cube"},      {"blocks", WordClass::kNoun, "cube"},
    {"sphere", WordClass::kNoun, "sphere"},   {"spheres", WordClass::kNoun, "sphere"},
    {"ball", WordClass::kNoun, "sphere"},     {"balls", WordClass::kNoun, "sphere"},
    {"cylinder", WordClass::kNoun, "cylinder"}, {"cylinders", WordClass::kNoun, "cylinder"},
    {"bowl", WordClass::kNoun, "bowl"},       {"bowls", WordClass::kNoun, "bowl"},
    {"object", WordClass::kNoun, "object"},   {"objects", WordClass::kNoun, "object"},
    {"thing", WordClass::kNoun, "object"},    {"things", WordClass::kNoun, "object"},
    {"is", WordClass::kCopula, "is"},         {"are", WordClass::kCopula, "is"},
    {"put", WordClass::kVerb, "put"},         {"place", WordClass::kVerb, "place"},
    {"move", WordClass::kVerb, "move"},       {"set", WordClass::kVerb, "set"},
    {"left", WordClass::kRelation, "left"},   {"right", WordClass::kRelation, "right"},
    {"front", WordClass::kRelation, "front"}, {"behind", WordClass::kRelation, "behind"},
    {"in", WordClass::kRelation, "in"},       {"inside", WordClass::kRelation, "inside"},
    {"into", WordClass::kRelation, "into"},   {"on", WordClass::kRelation, "on"},
    {"onto", WordClass::kRelation, "onto"},   {"top", WordClass::kRelation, "top"},
    {"of", WordClass::kRelation, "of"},       {"to", WordClass::kRelation, "to"},
    {"and", WordClass::kAnd, "and"},          {",", WordClass::kComma, ","},
    {".", WordClass::kPeriod, "."},
};

struct Pattern {
  std::array<const char*, 5> words;  // nullptr-terminated
  const char* relation;
};

// Every way to say each relation. "the" inside "to the left of" is matched
// here, before it could be read as a determiner.
constexpr Pattern kPatterns[] = {
    {{"to", "the", "left", "of"}, "left"},
    {{"left", "of"}, "left"},
    {{"to", "the", "right", "of"}, "right"},
    {{"right", "of"}, "right"},
    {{"in", "front", "of"}, "front"},
    {{"behind"}, "behind"},
    {{"left", "behind"}, "left-behind"},
    {{"right", "behind"}, "right-behind"},
    {{"left", "in", "front", "of"}, "left-front"},
    {{"left", "front", "of"}, "left-front"},
    {{"left", "front"}, "left-front"},
    {{"right", "in", "front", "of"}, "right-front"},
    {{"right", "front", "of"}, "right-front"},
    {{"right", "front"}, "right-front"},
    {{"in"}, "in"},
    {{"inside", "of"}, "in"},
    {{"inside"}, "in"},
    {{"into"}, "in"},
    {{"on", "top", "of"}, "on"},
    {{"on"}, "on"},
    {{"onto"}, "on"},
};

const std::array<std::string, 10> kRelationNames = {
    "left", "right", "front", "behind", "left-behind", "right-behind", "left-front", "right-front", "in", "on"};
const std::array<const char*, 10> kRelationPhrases = {
    "left of", "right of", "in front of", "behind", "left behind", "right behind",
    "left in front of", "right in front of", "in", "on"};

const std::map<std::string_view, Lexeme>& Table() {
  static const std::map<std::string_view, Lexeme> table = [] {
    std::map<std::string_view, Lexeme> t;
    for (const Entry& e : kEntries) t.emplace(e.word, Lexeme{e.word_class, e.meaning});
    return t;
  }();
  return table;
}

}  // namespace

std::optional<Lexeme> LookUp(std::string_view word) {
  const auto& table = Table();
  auto it = table.find(word);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::span<const std::string> KnownWords() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> w;
    for (const Entry& e : kEntries) w.emplace_back(e.word);
    return w;
  }();
  return words;
}

std::span<const std::string> RelationNames() { return kRelationNames; }

std::optional<std::pair<std::string_view, size_t>> MatchRelation(std::span<const std::string> words) {
  std::optional<std::pair<std::string_view, size_t>> best;
  for (const Pattern& p : kPatterns) {
    size_t n = 0;
    while (n < p.words.size() && p.words[n] != nullptr) ++n;
    if (n > words.size() || (best && best->second >= n)) continue;
    bool match = true;
    for (size_t i = 0; i < n && match; ++i) match = words[i] == p.words[i];
    if (match) best = std::pair<std::string_view, size_t>(p.relation, n);
  }
  return best;
}

std::string_view RelationPhrase(std::string_view name) {
  for (size_t i = 0; i < kRelationNames.size(); ++i)
    if (kRelationNames[i] == name) return kRelationPhrases[i];
  return name;
}

}  // namespace els
