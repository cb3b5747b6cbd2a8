#include "lang/question.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <optional>

#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/base/quote.h"

namespace els {
namespace {

constexpr std::string_view kAttr = "ATTR";  // a pattern word: any attribute noun

std::string_view AttributeOf(std::string_view form) {
  const std::optional<Lexeme> l = LookUp(form);
  if (!l) return "";
  for (std::string_view a : {"color", "size", "shape", "material"})
    if (l->meaning == a) return a;
  return "";
}

// A colour, size or material word ("red", "tiny", "shiny"): the attribute it gives, else "".
std::string_view AdjectiveOf(std::string_view form) {
  const std::optional<Lexeme> l = LookUp(form);
  if (!l) return "";
  switch (l->word_class) {
    case WordClass::kColor: return "color";
    case WordClass::kSize: return "size";
    case WordClass::kMaterial: return "material";
    default: return "";
  }
}

std::string_view MeaningOf(std::string_view form) {
  const std::optional<Lexeme> l = LookUp(form);
  return l ? l->meaning : "";
}

bool IsCopula(std::string_view form) {
  const std::optional<Lexeme> l = LookUp(form);
  return l && l->word_class == WordClass::kCopula && l->meaning == "is";
}

// The column a status message points at ("column 12: ..."), or 0.
int ErrorColumn(const Status& s) {
  const std::string& m = s.message();
  if (!m.starts_with("column ")) return 0;
  return std::atoi(m.c_str() + 7);
}

class Reader {
 public:
  Reader(std::string_view text, std::vector<TypedWord> words) : text_(text), w_(std::move(words)) {}

  StatusOr<Question> Read() {
    // "there is X; ...": a topic that "it" names.
    size_t from = 0;
    if (Is(0, {"there"}) && w_.size() > 1 && IsCopula(w_[1].form)) {
      const auto semicolon = std::find_if(w_.begin(), w_.end(), [](const TypedWord& w) { return w.form == ";"; });
      if (semicolon != w_.end()) {
        topic_.assign(w_.begin(), semicolon + 1);
        from = static_cast<size_t>(semicolon - w_.begin()) + 1;
      }
    }
    ELS_RETURN_IF_ERROR(Frame(from));
    for (const DependencyTree& part : q_.parts) {
      if (!AsksAboutOne(q_)) break;
      const Mention& target = part.mentions[part.target];
      if (target.plural && target.ordinal == 0)
        return Error(part.words[target.words[0]].column,
                     Quote(PhraseText(part, part.target)) + " are several; ask about one (\"the red cube\"), or "
                     "count them (\"how many ...\")");
    }
    return std::move(q_);
  }

 private:
  const std::string& F(size_t i) const {
    static const std::string kNone;
    return i < w_.size() ? w_[i].form : kNone;
  }
  // Whether the words from i are `seq` (kAttr: an attribute noun).
  bool Is(size_t i, std::initializer_list<std::string_view> seq) const {
    for (std::string_view s : seq) {
      if (i >= w_.size()) return false;
      if (s == kAttr ? AttributeOf(w_[i].form).empty() : w_[i].form != s) return false;
      ++i;
    }
    return true;
  }
  // Whether a relation phrase starts at word i ("left of", "behind").
  bool RelationFrom(size_t i) const {
    std::vector<std::string> forms;
    for (size_t k = i; k < w_.size() && k < i + 8; ++k) forms.push_back(w_[k].form);
    return !forms.empty() && MatchRelation(forms).has_value();
  }
  int Column(size_t i) const {
    return i < w_.size() ? w_[i].column : w_.empty() ? 1 : w_.back().column + static_cast<int>(w_.back().form.size());
  }
  Status Error(int column, std::string_view message) const { return InvalidArgument(PointAt(text_, column, message)); }
  Status Incomplete(size_t at, std::string_view what) const {
    return Status(StatusCode::kIncomplete, PointAt(text_, Column(at), "expected " + std::string(what)));
  }

  // Words [a, b) as a part.
  StatusOr<DependencyTree> Part(size_t a, size_t b) const {
    if (a >= b) return Incomplete(a, "a noun phrase such as \"the red cube\"");
    return PartOf(std::vector<TypedWord>(w_.begin() + static_cast<long>(a), w_.begin() + static_cast<long>(b)));
  }
  // `words` as a part; when they say "it" after a topic, the topic's clause
  // and these words, or the topic alone for a lone "it".
  StatusOr<DependencyTree> PartOf(std::vector<TypedWord> words) const {
    const bool it = !topic_.empty() &&
                    std::any_of(words.begin(), words.end(), [](const TypedWord& w) { return w.form == "it"; });
    if (!it) return ParseQuestionPart(text_, words);
    std::vector<TypedWord> with = topic_;
    if (words.size() == 1) with.pop_back();
    else with.insert(with.end(), words.begin(), words.end());
    return ParseQuestionPart(text_, with);
  }

  // Two parts split at one of `cuts` (each: where the first ends, where the
  // second starts): the first cut at which both parse, else the error that
  // got furthest.
  Status Split(size_t a, size_t b, const std::vector<std::pair<size_t, size_t>>& cuts, std::string_view what) {
    std::optional<Status> furthest;
    for (const auto& [end, start] : cuts) {
      StatusOr<DependencyTree> first = Part(a, end);
      StatusOr<DependencyTree> second = first.ok() ? Part(start, b) : first.status();
      if (second.ok()) {
        q_.parts = {std::move(*first), std::move(*second)};
        return Status::Ok();
      }
      if (!furthest || ErrorColumn(second.status()) > ErrorColumn(*furthest)) furthest = second.status();
    }
    if (furthest) return *furthest;
    return Error(Column(a), "expected " + std::string(what));
  }

  Status One(size_t a, size_t b) {
    ELS_ASSIGN_OR_RETURN(part, Part(a, b));
    q_.parts = {std::move(part)};
    return Status::Ok();
  }

  // Every i in [a, b) where `seq` starts, as cuts that drop `seq`.
  std::vector<std::pair<size_t, size_t>> Cuts(size_t a, size_t b, std::initializer_list<std::string_view> seq) const {
    std::vector<std::pair<size_t, size_t>> cuts;
    for (size_t i = a; i < b; ++i)
      if (Is(i, seq) && i + seq.size() <= b) cuts.emplace_back(i, i + seq.size());
    return cuts;
  }

  Status Count(size_t a) {
    q_.kind = QuestionKind::kCount;
    size_t b = w_.size();
    // "... do you see", "... in total", "... visible": not the set's.
    for (auto tail : {std::initializer_list<std::string_view>{"do", "you", "see"},
                      std::initializer_list<std::string_view>{"can", "you", "see"},
                      std::initializer_list<std::string_view>{"in", "total"},
                      std::initializer_list<std::string_view>{"visible"}})
      if (b >= a + tail.size() && Is(b - tail.size(), tail)) b -= tail.size();
    // "are there" after the set ("how many cubes are there [left of the ball]").
    for (size_t i = a + 1; i + 1 < b; ++i)
      if (IsCopula(F(i)) && F(i + 1) == "there") {
        w_.erase(w_.begin() + static_cast<long>(i), w_.begin() + static_cast<long>(i) + 2);
        b -= 2;
        break;
      }
    // "how many things are blue": "blue things".
    size_t k = b;
    while (k > a && !AdjectiveOf(F(k - 1)).empty()) --k;
    if (k < b && k > a + 1 && IsCopula(F(k - 1))) {
      std::vector<TypedWord> adjectives(w_.begin() + static_cast<long>(k), w_.begin() + static_cast<long>(b));
      return OneOf(WithAdjectives(a, k - 1, adjectives));
    }
    return One(a, b);
  }

  // Words [a, b) with `adjectives` put after their determiner, if any.
  std::vector<TypedWord> WithAdjectives(size_t a, size_t b, const std::vector<TypedWord>& adjectives) const {
    std::vector<TypedWord> out(w_.begin() + static_cast<long>(a), w_.begin() + static_cast<long>(b));
    const std::optional<Lexeme> first = out.empty() ? std::nullopt : LookUp(out[0].form);
    const size_t at = first && first->word_class == WordClass::kDeterminer ? 1 : 0;
    out.insert(out.begin() + static_cast<long>(at), adjectives.begin(), adjectives.end());
    return out;
  }

  Status OneOf(std::vector<TypedWord> words) {
    ELS_ASSIGN_OR_RETURN(part, PartOf(std::move(words)));
    q_.parts = {std::move(part)};
    return Status::Ok();
  }

  // "is the number of X greater than the number of Y", after "is the number of".
  Status NumberComparison(size_t a) {
    q_.kind = QuestionKind::kCompareCount;
    const size_t b = w_.size();
    struct Form {
      std::initializer_list<std::string_view> words;
      const char* comparison;
    };
    for (const Form& f : {Form{{"greater", "than", "the", "number", "of"}, "more"},
                          Form{{"more", "than", "the", "number", "of"}, "more"},
                          Form{{"less", "than", "the", "number", "of"}, "fewer"},
                          Form{{"fewer", "than", "the", "number", "of"}, "fewer"},
                          Form{{"the", "same", "as", "the", "number", "of"}, "same"},
                          Form{{"equal", "to", "the", "number", "of"}, "same"}}) {
      const auto cuts = Cuts(a, b, f.words);
      if (cuts.empty()) continue;
      q_.comparison = f.comparison;
      return Split(a, b, cuts, "two sets to compare");
    }
    return Error(Column(a), "expected \"is the number of X greater than / less than / the same as the number of Y\"");
  }

  // "X the same ATTR as Y", "X made of the same material as Y", "X have the
  // same ATTR as Y": the split, from word a.
  Status SameAs(size_t a, std::initializer_list<std::initializer_list<std::string_view>> forms) {
    q_.kind = QuestionKind::kCompare;
    const size_t b = w_.size();
    std::vector<std::pair<size_t, size_t>> cuts;
    for (const auto& f : forms)
      for (const auto& c : Cuts(a, b, f)) cuts.push_back(c);
    std::sort(cuts.begin(), cuts.end());
    if (cuts.empty()) return Error(Column(a), "expected \"the same color / size / shape / material as\"");
    // The attribute: the word before "as" in the first cut.
    q_.attribute = std::string(AttributeOf(F(cuts[0].second - 2)));
    std::vector<std::pair<size_t, size_t>> same;
    for (const auto& c : cuts)
      if (AttributeOf(F(c.second - 2)) == q_.attribute) same.push_back(c);
    // "... as the color of the Y": the attribute said again.
    for (auto& [end, start] : same)
      if (Is(start, {"the", kAttr, "of"})) start += 3;
    return Split(a, b, same, "two things to compare");
  }

  // "X and Y", ending at b: the two parts.
  Status Pair(size_t a, size_t b) { return Split(a, b, Cuts(a, b, {"and"}), "\"X and Y\""); }

  Status Frame(size_t a) {
    const size_t n = w_.size();
    if (a >= n) return Incomplete(a, "a question");
    if (Is(a, {"how", "many"})) return Count(a + 2);
    if (Is(a, {"what", "number", "of"})) return Count(a + 3);
    if (Is(a, {"how", "big"}) && IsCopula(F(a + 2))) return Query("size", a + 3, n);
    if (F(a) == "what" || F(a) == "which") {
      // "what is left of the cube": the shape of the thing left of it.
      if (IsCopula(F(a + 1)) && RelationFrom(a + 2)) {
        w_[a].form = "the";
        w_[a + 1].form = "thing";
        return Query("shape", a, n);
      }
      // "which object is left of the ball": its shape.
      if (F(a) == "which" && AttributeOf(F(a + 1)).empty()) {
        w_[a].form = "the";
        return Query("shape", a, n);
      }
      if (!AttributeOf(F(a + 1)).empty()) {
        const std::string attribute(AttributeOf(F(a + 1)));
        if (IsCopula(F(a + 2))) {
          size_t b = n;
          if (attribute == "material" && Is(n - 2, {"made", "of"})) b -= 2;
          return Query(attribute, a + 3, b);
        }
        if (MeaningOf(F(a + 2)) == "do" && MeaningOf(F(n - 1)) == "have")
          return Query(attribute, a + 3, n - 1);
        return Error(Column(a + 2), "expected \"is\" (\"what " + attribute + " is the cube?\")");
      }
      if (IsCopula(F(a + 1))) {
        if (Is(a + 2, {"the", kAttr, "of"})) return Query(std::string(AttributeOf(F(a + 3))), a + 5, n);
        if (n >= a + 4 && Is(n - 2, {"made", "of"})) return Query("material", a + 2, n - 2);
        return Query("shape", a + 2, n);
      }
      return Error(Column(a + 1), "expected \"what color / size / shape / material is ...\" or \"what number of\"");
    }
    if (IsCopula(F(a))) {
      if (Is(a + 1, {"the", "number", "of"})) return NumberComparison(a + 4);
      if (Is(a + 1, {"the", kAttr, "of"})) {
        q_.kind = QuestionKind::kCompare;
        q_.attribute = AttributeOf(F(a + 2));
        auto cuts = Cuts(a + 4, n, {"the", "same", "as"});
        for (auto& [end, start] : cuts)
          if (Is(start, {"the", kAttr, "of"})) start += 3;
        return Split(a + 4, n, cuts, "\"the same as\"");
      }
      if (F(a + 1) == "there") {
        if (F(a + 2) == "more" || F(a + 2) == "fewer") {
          q_.kind = QuestionKind::kCompareCount;
          q_.comparison = LookUp(F(a + 2))->meaning;
          return Split(a + 3, n, Cuts(a + 3, n, {"than"}), "\"more X than Y\"");
        }
        if (Is(a + 2, {"the", "same", "number", "of"}) || Is(a + 2, {"an", "equal", "number", "of"})) {
          q_.kind = QuestionKind::kCompareCount;
          q_.comparison = "same";
          return Pair(a + 6, n);
        }
        if (Is(a + 2, {"as", "many"})) {
          q_.kind = QuestionKind::kCompareCount;
          q_.comparison = "same";
          return Split(a + 4, n, Cuts(a + 4, n, {"as"}), "\"as many X as Y\"");
        }
        q_.kind = QuestionKind::kExist;
        return One(a + 2, n);
      }
      if (F(a + 1) == "any" && F(n - 1) == "visible") {
        q_.kind = QuestionKind::kExist;
        return One(a + 1, n - 1);
      }
      // "are all cylinders rubber": as many cylinders as rubber cylinders.
      if (F(a + 1) == "all") {
        size_t k = n;
        while (k > a + 2 && !AdjectiveOf(F(k - 1)).empty()) --k;
        if (k == n || k <= a + 2) return Error(Column(n), "expected what they all are: \"are all cubes red?\"");
        q_.kind = QuestionKind::kCompareCount;
        q_.comparison = "same";
        const std::vector<TypedWord> adjectives(w_.begin() + static_cast<long>(k), w_.end());
        ELS_ASSIGN_OR_RETURN(all, Part(a + 2, k));
        ELS_ASSIGN_OR_RETURN(such, PartOf(WithAdjectives(a + 2, k, adjectives)));
        q_.parts = {std::move(all), std::move(such)};
        return Status::Ok();
      }
      // "are X and Y made of the same material", "are X and Y the same size"
      for (auto tail : {std::initializer_list<std::string_view>{"made", "of", "the", "same", kAttr},
                        std::initializer_list<std::string_view>{"of", "the", "same", kAttr},
                        std::initializer_list<std::string_view>{"the", "same", kAttr}}) {
        if (n < a + 1 + tail.size() || !Is(n - tail.size(), tail)) continue;
        q_.kind = QuestionKind::kCompare;
        q_.attribute = AttributeOf(F(n - 1));
        return Pair(a + 1, n - tail.size());
      }
      // "is the cube bigger than the ball"
      for (size_t k = a + 2; k + 1 < n; ++k) {
        const std::string_view m = MeaningOf(F(k));
        if ((m != "larger" && m != "smaller") || F(k + 1) != "than") continue;
        q_.kind = QuestionKind::kCompare;
        q_.attribute = "size";
        q_.comparison = m;
        return Split(a + 1, n, {{k, k + 2}}, "two things to compare");
      }
      if (!Cuts(a + 1, n, {"the", "same", kAttr, "as"}).empty() || !Cuts(a + 1, n, {"made", "of", "the", "same"}).empty())
        return SameAs(a + 1, {{"the", "same", kAttr, "as"}, {"made", "of", "the", "same", kAttr, "as"}});
      // "is the cube red", "is the ball made of metal", "is the thing a cube"
      if (n >= a + 3) {
        const std::string_view adjective = AdjectiveOf(F(n - 1));
        const std::optional<Lexeme> last = LookUp(F(n - 1));
        const bool shape = last && last->word_class == WordClass::kNoun && !last->plural && last->meaning != "object" &&
                           (F(n - 2) == "a" || F(n - 2) == "an");
        if (!adjective.empty() || shape) {
          q_.kind = QuestionKind::kVerify;
          q_.attribute = shape ? "shape" : std::string(adjective);
          q_.value = last->meaning;
          size_t b = n - (shape ? 2 : 1);
          if (b >= a + 3 && Is(b - 2, {"made", "of"})) b -= 2;
          return One(a + 1, b);
        }
      }
      // "is anything behind the ball", "are cubes left of the ball"
      q_.kind = QuestionKind::kExist;
      return One(a + 1, n);
    }
    if (MeaningOf(F(a)) == "do") {
      if (n >= a + 5 && Is(n - 4, {"have", "the", "same", kAttr})) {
        q_.kind = QuestionKind::kCompare;
        q_.attribute = AttributeOf(F(n - 1));
        return Pair(a + 1, n - 4);
      }
      return SameAs(a + 1, {{"have", "the", "same", kAttr, "as"}});
    }
    // "X is what color", "X has what size", "X is made of what material"
    for (size_t k = n; k-- > a + 1;) {
      if ((IsCopula(F(k)) || MeaningOf(F(k)) == "have") && F(k + 1) == "what" && !AttributeOf(F(k + 2)).empty() &&
          k + 3 == n)
        return Query(std::string(AttributeOf(F(k + 2))), a, k);
      if (IsCopula(F(k)) && Is(k + 1, {"made", "of", "what"}) && (k + 4 == n || Is(k + 4, {"material"})))
        return Query("material", a, k);
    }
    return Error(Column(a), "not a question els can answer: ask \"how many ...\", \"what color is ...\", \"is there "
                            "a ...\", \"is the X the same size as the Y\", \"are there more X than Y\" (see \"help ask\")");
  }

  Status Query(std::string attribute, size_t a, size_t b) {
    q_.kind = QuestionKind::kQuery;
    q_.attribute = std::move(attribute);
    return One(a, b);
  }

  std::string_view text_;
  std::vector<TypedWord> w_;
  std::vector<TypedWord> topic_;  // "there is X ;", with its ";"
  Question q_;
};

}  // namespace

std::string_view Name(QuestionKind kind) {
  switch (kind) {
    case QuestionKind::kExist: return "exist";
    case QuestionKind::kCount: return "count";
    case QuestionKind::kQuery: return "query";
    case QuestionKind::kVerify: return "verify";
    case QuestionKind::kCompare: return "compare";
    case QuestionKind::kCompareCount: return "compare-count";
  }
  return "";
}

bool LooksLikeQuestion(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.ends_with("?")) return true;
  // The first word of the text, or of its last part after ";" ("there is a ball; what color is it").
  const size_t semicolon = text.rfind(';');
  std::string_view rest = semicolon == std::string_view::npos ? text : text.substr(semicolon + 1);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.remove_prefix(1);
  std::string first;
  for (char c : rest) {
    if (std::isspace(static_cast<unsigned char>(c))) break;
    first += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return first == "how" || first == "what" || first == "which" || first == "does" || first == "do" ||
         first == "is" || first == "are";
}

StatusOr<Question> ParseQuestion(std::string_view text) {
  ELS_ASSIGN_OR_RETURN(typed, TokenizeUtterance(text));
  // "another" is "an other"; "anything [else]" is "any [other] thing"; "its
  // color" is "the color of it".
  std::vector<TypedWord> words;
  for (size_t i = 0; i < typed.size(); ++i) {
    const TypedWord& w = typed[i];
    if (w.form == "its" && i + 1 < typed.size() && !AttributeOf(typed[i + 1].form).empty()) {
      words.push_back({"the", w.column});
      words.push_back(typed[++i]);
      words.push_back({"of", w.column});
      words.push_back({"it", w.column});
    } else if (w.form == "another") {
      words.push_back({"an", w.column});
      words.push_back({"other", w.column});
    } else if (MeaningOf(w.form) == "anything") {  // "anything", "something"
      words.push_back({"any", w.column});
      if (i + 1 < typed.size() && typed[i + 1].form == "else") words.push_back({"other", typed[++i].column});
      words.push_back({"thing", w.column});
    } else {
      words.push_back(w);
    }
  }
  if (!words.empty() && (words.back().form == "?" || words.back().form == ".")) words.pop_back();
  for (const TypedWord& w : words)
    if (w.form == "?")
      return InvalidArgument(PointAt(text, w.column, "one question at a time: \"?\" ends it"));
  if (words.empty()) return Status(StatusCode::kIncomplete, PointAt(text, 1, "expected a question"));
  return Reader(text, std::move(words)).Read();
}

namespace {

class ProgramWriter {
 public:
  explicit ProgramWriter(std::vector<ProgramStep>& steps) : steps_(steps) {}

  int Add(std::string function, std::vector<int> inputs = {}) {
    steps_.push_back({std::move(function), std::move(inputs)});
    return static_cast<int>(steps_.size()) - 1;
  }

  // The set mention m denotes.
  int Set(const DependencyTree& t, int m) {
    const Mention& mention = t.mentions[m];
    if (mention.pronoun) {
      if (mention.outside) return Add("discourse");
      const int defining = t.objects[mention.object].mentions[0];
      if (defining != m) return Named(t, defining);
    }
    int s = Add("scene");
    const Attributes& a = mention.attributes;
    for (const auto& [name, value] : {std::pair<const char*, const std::string&>{"size", a.size},
                                      {"color", a.color}, {"material", a.material}, {"shape", a.shape}})
      if (!value.empty() && value != "object") s = Add(std::string("filter_") + name + "[" + value + "]", {s});
    const std::vector<int>& mods = mention.modifiers;
    for (size_t i = 0; i < mods.size();) {
      std::vector<int> group;
      size_t end = i;
      do {
        const Relation& r = t.relations[mods[end]];
        const int anchor = Named(t, r.object);
        const std::string_view same = SameAttribute(r.name);
        if (r.name == "is") group.push_back(anchor);
        else if (!same.empty()) group.push_back(Add("same_" + std::string(same), {anchor}));
        else group.push_back(Add("relate[" + r.name + "]", {anchor}));
        ++end;
      } while (end < mods.size() && t.relations[mods[end]].alternative);
      const int g = group.size() == 1 ? group[0] : Add("union", group);
      s = Add("intersect", {s, g});
      i = end;
    }
    if (mention.ordinal > 0)
      s = Add("ordinal[" + std::string(OrdinalWord(mention.ordinal)) + " from " +
                  (mention.from.empty() ? "left" : mention.from) + "]",
              {s});
    return s;
  }

  // The set, made unique where the phrase names one object.
  int Named(const DependencyTree& t, int m) {
    const int s = Set(t, m);
    return NamesOne(t, m) ? Add("unique", {s}) : s;
  }

 private:
  std::vector<ProgramStep>& steps_;
};

}  // namespace

std::vector<ProgramStep> QuestionProgram(const Question& q) {
  std::vector<ProgramStep> steps;
  ProgramWriter w(steps);
  std::vector<int> outs;
  for (const DependencyTree& t : q.parts) {
    const int s = w.Set(t, t.target);
    switch (q.kind) {
      case QuestionKind::kExist: outs.push_back(w.Add("exist", {s})); break;
      case QuestionKind::kCount:
      case QuestionKind::kCompareCount: outs.push_back(w.Add("count", {s})); break;
      case QuestionKind::kQuery:
      case QuestionKind::kVerify:
      case QuestionKind::kCompare: outs.push_back(w.Add("query_" + q.attribute, {w.Add("unique", {s})})); break;
    }
  }
  if (q.kind == QuestionKind::kVerify) w.Add("equal[" + q.value + "]", outs);
  if (q.kind == QuestionKind::kCompare)
    w.Add(q.comparison.empty() ? "equal_" + q.attribute : q.comparison + "_" + q.attribute, outs);
  if (q.kind == QuestionKind::kCompareCount)
    w.Add(q.comparison == "more" ? "greater_than" : q.comparison == "fewer" ? "less_than" : "equal_integer", outs);
  return steps;
}

bool AsksAboutOne(const Question& q) {
  return q.kind == QuestionKind::kQuery || q.kind == QuestionKind::kVerify || q.kind == QuestionKind::kCompare;
}

std::string AnswerFrom(const Question& q, const std::vector<int>& counts, const std::vector<std::string>& values) {
  auto yes = [](bool b) { return std::string(b ? "yes" : "no"); };
  switch (q.kind) {
    case QuestionKind::kExist: return yes(counts.at(0) > 0);
    case QuestionKind::kCount: return std::to_string(counts.at(0));
    case QuestionKind::kQuery: return values.at(0);
    case QuestionKind::kVerify: return yes(values.at(0) == q.value);
    case QuestionKind::kCompare:
      if (q.comparison == "larger") return yes(values.at(0) == "large" && values.at(1) == "small");
      if (q.comparison == "smaller") return yes(values.at(0) == "small" && values.at(1) == "large");
      return yes(values.at(0) == values.at(1));
    case QuestionKind::kCompareCount: {
      const int a = counts.at(0), b = counts.at(1);
      return yes(q.comparison == "more" ? a > b : q.comparison == "fewer" ? a < b : a == b);
    }
  }
  return "";
}

std::string ProgramText(const std::vector<ProgramStep>& program) {
  std::string out;
  for (size_t i = 0; i < program.size(); ++i) {
    out += (i ? "; " : "") + std::to_string(i) + " " + program[i].function;
    if (program[i].inputs.empty()) continue;
    out += "(";
    for (size_t k = 0; k < program[i].inputs.size(); ++k) out += (k ? "," : "") + std::to_string(program[i].inputs[k]);
    out += ")";
  }
  return out;
}

}  // namespace els
