#include "lang/lexicon.h"

#include <algorithm>
#include <array>
#include <map>
#include <unordered_map>

namespace els {
namespace {

struct Entry {
  const char* word;
  WordClass word_class;
  const char* meaning;
  bool plural = false;
};

using W = WordClass;

constexpr Entry kEntries[] = {
    {"a", W::kDeterminer, "a"},       {"an", W::kDeterminer, "a"},
    {"the", W::kDeterminer, "the"},   {"any", W::kDeterminer, "any"},
    {"both", W::kDeterminer, "both"}, {"every", W::kDeterminer, "any"},
    {"gray", W::kColor, "gray"},      {"grey", W::kColor, "gray"},
    {"red", W::kColor, "red"},        {"blue", W::kColor, "blue"},
    {"green", W::kColor, "green"},    {"brown", W::kColor, "brown"},
    {"purple", W::kColor, "purple"},  {"cyan", W::kColor, "cyan"},
    {"yellow", W::kColor, "yellow"},
    {"large", W::kSize, "large"},     {"big", W::kSize, "large"},
    {"small", W::kSize, "small"},     {"tiny", W::kSize, "small"},
    {"rubber", W::kMaterial, "rubber"}, {"matte", W::kMaterial, "rubber"},
    {"metal", W::kMaterial, "metal"}, {"metallic", W::kMaterial, "metal"},
    {"shiny", W::kMaterial, "metal"},
    {"cube", W::kNoun, "cube"},       {"cubes", W::kNoun, "cube", true},
    {"block", W::kNoun, "cube"},      {"blocks", W::kNoun, "cube", true},
    {"sphere", W::kNoun, "sphere"},   {"spheres", W::kNoun, "sphere", true},
    {"ball", W::kNoun, "sphere"},     {"balls", W::kNoun, "sphere", true},
    {"cylinder", W::kNoun, "cylinder"}, {"cylinders", W::kNoun, "cylinder", true},
    {"bowl", W::kNoun, "bowl"},       {"bowls", W::kNoun, "bowl", true},
    {"object", W::kNoun, "object"},   {"objects", W::kNoun, "object", true},
    {"thing", W::kNoun, "object"},    {"things", W::kNoun, "object", true},
    {"one", W::kNumber, "1"},         {"two", W::kNumber, "2"},
    {"three", W::kNumber, "3"},       {"four", W::kNumber, "4"},
    {"five", W::kNumber, "5"},        {"six", W::kNumber, "6"},
    {"seven", W::kNumber, "7"},       {"eight", W::kNumber, "8"},
    {"nine", W::kNumber, "9"},        {"ten", W::kNumber, "10"},
    {"1", W::kNumber, "1"},           {"2", W::kNumber, "2"},
    {"3", W::kNumber, "3"},           {"4", W::kNumber, "4"},
    {"5", W::kNumber, "5"},           {"6", W::kNumber, "6"},
    {"7", W::kNumber, "7"},           {"8", W::kNumber, "8"},
    {"9", W::kNumber, "9"},           {"10", W::kNumber, "10"},
    {"first", W::kOrdinal, "1"},      {"second", W::kOrdinal, "2"},
    {"third", W::kOrdinal, "3"},      {"fourth", W::kOrdinal, "4"},
    {"fifth", W::kOrdinal, "5"},      {"sixth", W::kOrdinal, "6"},
    {"seventh", W::kOrdinal, "7"},    {"eighth", W::kOrdinal, "8"},
    {"ninth", W::kOrdinal, "9"},      {"nineth", W::kOrdinal, "9"},
    {"tenth", W::kOrdinal, "10"},
    {"1st", W::kOrdinal, "1"},        {"2nd", W::kOrdinal, "2"},
    {"3rd", W::kOrdinal, "3"},        {"4th", W::kOrdinal, "4"},
    {"5th", W::kOrdinal, "5"},        {"6th", W::kOrdinal, "6"},
    {"7th", W::kOrdinal, "7"},        {"8th", W::kOrdinal, "8"},
    {"9th", W::kOrdinal, "9"},        {"10th", W::kOrdinal, "10"},
    {"last", W::kOrdinal, "last"},
    {"leftmost", W::kOrdinal, "1 left"}, {"rightmost", W::kOrdinal, "1 right"},
    {"frontmost", W::kOrdinal, "1 front"}, {"backmost", W::kOrdinal, "1 behind"},
    {"other", W::kOther, "other"},
    {"it", W::kPronoun, "it"},        {"them", W::kPronoun, "them", true},
    {"they", W::kPronoun, "them", true},
    {"that", W::kRelative, "that"},   {"which", W::kRelative, "that"},
    {"who", W::kRelative, "that"},
    {"is", W::kCopula, "is"},         {"are", W::kCopula, "is"},
    {"have", W::kCopula, "have"},     {"has", W::kCopula, "have"},
    {"there", W::kThere, "there"},
    {"find", W::kLead, "find"},       {"look", W::kLead, "look"},
    {"at", W::kLead, "at"},
    {"from", W::kFrom, "from"},
    {"either", W::kEither, "either"},
    {"put", W::kVerb, "put"},         {"place", W::kVerb, "place"},
    {"move", W::kVerb, "move"},       {"set", W::kVerb, "set"},
    {"pick", W::kVerb, "pick"},       {"grab", W::kVerb, "grab"},
    {"grasp", W::kVerb, "grasp"},     {"lift", W::kVerb, "lift"},
    {"up", W::kParticle, "up"},       {"down", W::kParticle, "down"},
    {"left", W::kRelation, "left"},   {"right", W::kRelation, "right"},
    {"front", W::kRelation, "front"}, {"behind", W::kRelation, "behind"},
    {"back", W::kRelation, "back"},
    {"in", W::kRelation, "in"},       {"inside", W::kRelation, "inside"},
    {"into", W::kRelation, "into"},   {"on", W::kRelation, "on"},
    {"onto", W::kRelation, "onto"},   {"top", W::kRelation, "top"},
    {"above", W::kRelation, "above"}, {"over", W::kRelation, "over"},
    {"atop", W::kRelation, "atop"},
    {"under", W::kRelation, "under"}, {"below", W::kRelation, "below"},
    {"beneath", W::kRelation, "beneath"}, {"underneath", W::kRelation, "underneath"},
    {"side", W::kRelation, "side"},
    {"near", W::kRelation, "near"},   {"next", W::kRelation, "next"},
    {"beside", W::kRelation, "beside"}, {"close", W::kRelation, "close"},
    {"closest", W::kRelation, "closest"}, {"nearest", W::kRelation, "nearest"},
    {"farthest", W::kRelation, "farthest"}, {"furthest", W::kRelation, "furthest"},
    {"same", W::kRelation, "same"},   {"as", W::kRelation, "as"},
    {"made", W::kRelation, "made"},
    {"color", W::kRelation, "color"}, {"colour", W::kRelation, "color"},
    {"size", W::kRelation, "size"},   {"shape", W::kRelation, "shape"},
    {"material", W::kRelation, "material"},
    {"of", W::kRelation, "of"},       {"to", W::kRelation, "to"},
    {"and", W::kAnd, "and"},          {"or", W::kOr, "or"},
    {",", W::kComma, ","},            {".", W::kPeriod, "."},
    {";", W::kSemicolon, ";"},
    {"?", W::kQuestion, "?"},
    {"how", W::kQuestion, "how"},     {"many", W::kQuestion, "many"},
    {"what", W::kQuestion, "what"},   {"number", W::kQuestion, "number"},
    {"does", W::kQuestion, "do"},     {"do", W::kQuestion, "do"},
    {"visible", W::kQuestion, "visible"}, {"more", W::kQuestion, "more"},
    {"fewer", W::kQuestion, "fewer"}, {"less", W::kQuestion, "fewer"},
    {"greater", W::kQuestion, "more"}, {"than", W::kQuestion, "than"},
    {"equal", W::kQuestion, "equal"}, {"its", W::kQuestion, "its"},
    {"else", W::kQuestion, "else"},   {"anything", W::kQuestion, "anything"},
    {"another", W::kQuestion, "another"},
    {"you", W::kQuestion, "you"},     {"see", W::kQuestion, "see"},
    {"can", W::kQuestion, "can"},     {"total", W::kQuestion, "total"},
    {"all", W::kQuestion, "all"},     {"bigger", W::kQuestion, "larger"},
    {"larger", W::kQuestion, "larger"}, {"smaller", W::kQuestion, "smaller"},
    {"something", W::kQuestion, "anything"},
};

struct Pattern {
  const char* words;  // space-separated
  const char* relation;
};

// Every way to say each relation. "the" inside "to the left of" is matched
// here, before it could be read as a determiner.
constexpr Pattern kPatterns[] = {
    {"left of", "left"},
    {"to the left of", "left"},
    {"on the left of", "left"},
    {"on the left side of", "left"},
    {"to the left side of", "left"},
    {"right of", "right"},
    {"to the right of", "right"},
    {"on the right of", "right"},
    {"on the right side of", "right"},
    {"to the right side of", "right"},
    {"in front of", "front"},
    {"front of", "front"},
    {"behind", "behind"},
    {"in back of", "behind"},
    {"at the back of", "behind"},
    {"left behind", "left-behind"},
    {"right behind", "right-behind"},
    {"left in front of", "left-front"},
    {"left front of", "left-front"},
    {"left front", "left-front"},
    {"right in front of", "right-front"},
    {"right front of", "right-front"},
    {"right front", "right-front"},
    {"in", "in"},
    {"inside of", "in"},
    {"inside", "in"},
    {"into", "in"},
    {"on top of", "on"},
    {"on", "on"},
    {"onto", "on"},
    {"atop", "on"},
    {"above", "on"},
    {"over", "on"},
    {"under", "under"},
    {"underneath", "under"},
    {"below", "under"},
    {"beneath", "under"},
    {"near", "near"},
    {"near to", "near"},
    {"next to", "near"},
    {"beside", "near"},
    {"close to", "near"},
    {"closest to", "closest"},
    {"nearest to", "closest"},
    {"nearest", "closest"},
    {"farthest from", "farthest"},
    {"furthest from", "farthest"},
    {"same color as", "same-color"},
    {"the same color as", "same-color"},
    {"of the same color as", "same-color"},
    {"same size as", "same-size"},
    {"the same size as", "same-size"},
    {"of the same size as", "same-size"},
    {"same shape as", "same-shape"},
    {"the same shape as", "same-shape"},
    {"of the same shape as", "same-shape"},
    {"same material as", "same-material"},
    {"the same material as", "same-material"},
    {"of the same material as", "same-material"},
    {"made of the same material as", "same-material"},
};

const std::array<std::string, 11> kRelationNames = {
    "left", "right", "front", "behind", "left-behind", "right-behind", "left-front", "right-front", "in", "on", "near"};
const std::array<std::string, 19> kTreeRelationNames = {
    "left", "right", "front", "behind", "left-behind", "right-behind", "left-front", "right-front", "in", "on", "near",
    "under", "is", "same-color", "same-size", "same-shape", "same-material", "closest", "farthest"};
const std::array<const char*, 19> kRelationPhrases = {
    "left of", "right of", "in front of", "behind", "left behind", "right behind", "left in front of",
    "right in front of", "in", "on", "near", "under", "is", "of the same color as", "of the same size as",
    "of the same shape as", "of the same material as", "closest to", "farthest from"};

const std::unordered_map<std::string_view, Lexeme>& Table() {
  static const std::unordered_map<std::string_view, Lexeme> table = [] {
    std::unordered_map<std::string_view, Lexeme> t;
    for (const Entry& e : kEntries) t.emplace(e.word, Lexeme{e.word_class, e.meaning, e.plural});
    return t;
  }();
  return table;
}

struct SplitPattern {
  std::vector<std::string> words;
  std::string_view relation;
};

const std::vector<SplitPattern>& Patterns() {
  static const std::vector<SplitPattern> patterns = [] {
    std::vector<SplitPattern> out;
    for (const Pattern& p : kPatterns) {
      SplitPattern s{{}, p.relation};
      std::string_view rest = p.words;
      while (!rest.empty()) {
        const size_t space = rest.find(' ');
        s.words.emplace_back(rest.substr(0, space));
        rest = space == std::string_view::npos ? "" : rest.substr(space + 1);
      }
      out.push_back(std::move(s));
    }
    return out;
  }();
  return patterns;
}

}  // namespace

std::optional<Lexeme> LookUp(std::string_view word) {
  const auto& table = Table();
  bool marked = false;
  if (word.size() > 3 && word.ends_with("(s)")) {
    word.remove_suffix(3);
    marked = true;
  }
  auto it = table.find(word);
  if (it == table.end() || (marked && (it->second.word_class != W::kNoun || it->second.plural))) return std::nullopt;
  Lexeme lexeme = it->second;
  lexeme.plural = lexeme.plural || marked;
  return lexeme;
}

bool PicksUp(std::string_view verb) { return verb == "pick" || verb == "grab" || verb == "grasp" || verb == "lift"; }

std::span<const std::string> KnownWords() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> w;
    for (const Entry& e : kEntries)
      if (e.word[0] < '0' || e.word[0] > '9') w.emplace_back(e.word);  // numbers in digits are no suggestion
    return w;
  }();
  return words;
}

std::span<const std::string> RelationNames() { return kRelationNames; }

std::span<const std::string> TreeRelationNames() { return kTreeRelationNames; }

std::optional<std::pair<std::string_view, bool>> LearnedRelation(std::string_view name) {
  if (name == "under") return std::pair<std::string_view, bool>("on", true);
  for (const std::string& n : kRelationNames)
    if (n == name) return std::pair<std::string_view, bool>(n, false);
  return std::nullopt;
}

std::string_view SameAttribute(std::string_view name) {
  return name.starts_with("same-") ? name.substr(5) : std::string_view();
}

bool IsSuperlative(std::string_view name) { return name == "closest" || name == "farthest"; }

std::optional<std::pair<std::string_view, size_t>> MatchRelation(std::span<const std::string> words) {
  std::optional<std::pair<std::string_view, size_t>> best;
  if (words.empty()) return best;
  // Most words start no relation phrase: only a relation word or "the" ("the same color as") can.
  const std::optional<Lexeme> first = LookUp(words[0]);
  if (!first || (first->word_class != W::kRelation && first->word_class != W::kDeterminer)) return best;
  // A relation word by its meaning ("colour" is "color"), any other as typed.
  std::array<std::string_view, 8> canonical;
  const size_t m = std::min(words.size(), canonical.size());
  for (size_t i = 0; i < m; ++i) {
    const std::optional<Lexeme> l = LookUp(words[i]);
    canonical[i] = l && l->word_class == W::kRelation ? l->meaning : std::string_view(words[i]);
  }
  for (const SplitPattern& p : Patterns()) {
    const size_t n = p.words.size();
    if (n > m || (best && best->second >= n)) continue;
    if (std::equal(p.words.begin(), p.words.end(), canonical.begin()))
      best = std::pair<std::string_view, size_t>(p.relation, n);
  }
  return best;
}

std::string_view Diagonal(std::string_view a, std::string_view b) {
  if (a == "left" || a == "right") std::swap(a, b);
  if ((b != "left" && b != "right") || (a != "front" && a != "behind")) return "";
  static const std::map<std::pair<std::string_view, std::string_view>, std::string_view> diagonals = {
      {{"behind", "left"}, "left-behind"}, {{"behind", "right"}, "right-behind"},
      {{"front", "left"}, "left-front"},   {{"front", "right"}, "right-front"}};
  return diagonals.at({a, b});
}

std::string_view RelationPhrase(std::string_view name) {
  for (size_t i = 0; i < kTreeRelationNames.size(); ++i)
    if (kTreeRelationNames[i] == name) return kRelationPhrases[i];
  return name;
}

std::string_view OrdinalWord(int rank) {
  static constexpr const char* kWords[] = {"first", "second", "third", "fourth", "fifth",
                                           "sixth", "seventh", "eighth", "ninth", "tenth"};
  return rank >= 1 && rank <= 10 ? kWords[rank - 1] : "";
}

}  // namespace els
