#include "vision/refexps.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "lang/lexicon.h"
#include "lang/parser.h"
#include "lang/question.h"
#include "world/attributes.h"
#include "world/random.h"
#include "world/relations.h"

namespace els {
namespace {

// Attribute subsets from shortest: shape, then colour, size, material added.
constexpr int kShape = 1, kColor = 2, kSize = 4, kMaterial = 8;
constexpr int kSubsets[] = {kShape, kShape | kColor, kShape | kSize, kShape | kColor | kSize,
                            kShape | kColor | kMaterial, kShape | kColor | kSize | kMaterial};

bool Fits(const Object& o, const Object& like, int subset) {
  return (!(subset & kShape) || o.shape == like.shape) && (!(subset & kColor) || o.color == like.color) &&
         (!(subset & kSize) || o.size == like.size) && (!(subset & kMaterial) || o.material == like.material);
}

std::string Phrase(const Object& o, int subset) {
  std::string p = "the";
  auto add = [&p](std::string_view word) { p.append(" ").append(word); };
  if (subset & kSize) add(Name(o.size));
  if (subset & kColor) add(Name(o.color));
  if (subset & kMaterial) add(Name(o.material));
  add(Name(o.shape));
  return p;
}

// The shortest subset that only object i of the scene fits, or 0.
int Unique(const Scene& scene, size_t i) {
  for (int subset : kSubsets) {
    int fitting = 0;
    for (const Object& o : scene.objects()) fitting += Fits(o, scene.object(i), subset);
    if (fitting == 1) return subset;
  }
  return 0;
}

}  // namespace

std::vector<Refexp> MakeRefexps(const Scene& scene, const std::vector<int>& visible) {
  std::vector<Refexp> refexps;
  for (int t : visible) {
    const Object& target = scene.object(t);
    if (const int subset = Unique(scene, t)) refexps.push_back({Phrase(target, subset), t, false, -1, "attributes"});
    // A relational one: the target's shape (and colour) phrase, a visible
    // anchor that is described uniquely, a directional relation that only
    // the target, of those fitting the phrase, has to the anchor.
    bool done = false;
    for (int head : {kShape, kShape | kColor}) {
      int fitting = 0;
      for (const Object& o : scene.objects()) fitting += Fits(o, target, head);
      if (fitting < 2) continue;
      for (int a : visible) {
        if (a == t || done) continue;
        const int anchor = Unique(scene, a);
        if (anchor == 0) continue;
        for (const std::string& relation : RelationNames()) {
          if (relation == "in" || relation == "on" || relation == "near" || !Holds(relation, target, scene.object(a)))
            continue;
          int holding = 0;
          for (size_t o = 0; o < scene.size(); ++o)
            holding += static_cast<int>(o) != a && Fits(scene.object(o), target, head) &&
                       Holds(relation, scene.object(o), scene.object(a));
          if (holding != 1) continue;
          refexps.push_back({Phrase(target, head) + " " + std::string(RelationPhrase(relation)) + " " +
                                 Phrase(scene.object(a), anchor),
                             t, true, a, "relations"});
          done = true;
          break;
        }
      }
      if (done) break;
    }
  }
  return refexps;
}


namespace {

bool FitsPhrase(const Attributes& a, const Object& o) {
  return (a.shape.empty() || a.shape == Name(o.shape)) && (a.color.empty() || a.color == Name(o.color)) &&
         (a.size.empty() || a.size == Name(o.size)) && (a.material.empty() || a.material == Name(o.material));
}

std::string_view AttributeOf(const Object& o, std::string_view attribute) {
  if (attribute == "color") return Name(o.color);
  if (attribute == "size") return Name(o.size);
  if (attribute == "shape") return Name(o.shape);
  return Name(o.material);
}

// A position along an ordinal's side: smaller comes first.
double SideKey(const Object& o, std::string_view side) {
  const Eigen::Vector3d& c = o.box.center;
  return side == "left" ? c.x() : side == "right" ? -c.x() : side == "front" ? c.y() : -c.y();
}

// TrueReferents, and the smallest gap along its side between an ordinal's
// pick and its neighbours (infinity without ordinals).
class Truth {
 public:
  Truth(const DependencyTree& t, const Scene& scene, const std::vector<int>& domain)
      : t_(t), scene_(scene), domain_(domain), den_(t.mentions.size()), done_(t.mentions.size(), false) {}

  const std::vector<int>& Den(int m) {
    if (done_[m]) return den_[m];
    done_[m] = true;  // a cycle denotes nothing
    const Mention& mention = t_.mentions[m];
    std::vector<int> set;
    if (mention.pronoun) {
      if (!mention.outside) set = Den(t_.objects[mention.object].mentions[0]);
      return den_[m] = set;
    }
    for (int j : domain_)
      if (FitsPhrase(mention.attributes, scene_.object(j))) set.push_back(j);
    std::vector<int> group;
    bool open = false;
    auto close = [&] {
      std::vector<int> kept;
      for (int j : set)
        if (std::find(group.begin(), group.end(), j) != group.end()) kept.push_back(j);
      set = std::move(kept);
      group.clear();
      open = false;
    };
    for (int r : mention.modifiers) {
      const Relation& rel = t_.relations[r];
      if (IsSuperlative(rel.name)) continue;
      if (!rel.alternative && open) close();
      open = true;
      const std::vector<int> anchors = Den(rel.object);
      const std::string_view same = SameAttribute(rel.name);
      for (int j : set) {
        bool holds = false;
        for (int k : anchors) {
          if ((k == j) != (rel.name == "is")) continue;
          holds = rel.name == "is" ||
                  (!same.empty() ? AttributeOf(scene_.object(j), same) == AttributeOf(scene_.object(k), same)
                                 : Holds(rel.name, scene_.object(j), scene_.object(k)));
          if (holds) break;
        }
        if (holds && std::find(group.begin(), group.end(), j) == group.end()) group.push_back(j);
      }
    }
    if (open) close();
    // A superlative needs one anchor: the member nearest to (furthest from) it.
    for (int r : mention.modifiers) {
      const Relation& rel = t_.relations[r];
      if (!IsSuperlative(rel.name)) continue;
      const std::vector<int> anchors = Den(rel.object);
      std::vector<std::pair<double, int>> by;
      for (int j : set) {
        if (anchors.size() != 1 || j == anchors[0]) continue;
        const double d = (scene_.object(j).box.center - scene_.object(anchors[0]).box.center).head<2>().norm();
        by.emplace_back(rel.name == "closest" ? d : -d, j);
      }
      std::sort(by.begin(), by.end());
      set.clear();
      if (!by.empty()) set = {by[0].second};
    }
    if (mention.ordinal > 0) {
      const std::string side = mention.from.empty() ? "left" : mention.from;
      std::sort(set.begin(), set.end(), [&](int a, int b) {
        return SideKey(scene_.object(a), side) < SideKey(scene_.object(b), side);
      });
      const size_t n = static_cast<size_t>(mention.ordinal);
      if (n > set.size()) {
        set.clear();
      } else {
        const double key = SideKey(scene_.object(set[n - 1]), side);
        if (n > 1) gap_ = std::min(gap_, key - SideKey(scene_.object(set[n - 2]), side));
        if (n < set.size()) gap_ = std::min(gap_, SideKey(scene_.object(set[n]), side) - key);
        set = {set[n - 1]};
      }
    }
    return den_[m] = set;
  }
  double gap() const { return gap_; }

 private:
  const DependencyTree& t_;
  const Scene& scene_;
  const std::vector<int>& domain_;
  std::vector<std::vector<int>> den_;
  std::vector<bool> done_;
  double gap_ = INFINITY;
};

// --- the words of the family generator ----------------------------------

constexpr const char* kSides[] = {"left", "right", "front", "behind"};

std::string RelationWords(std::string_view relation, Rng& rng) {
  static const std::vector<std::vector<const char*>> kWords = {
      {"left of", "to the left of", "on the left side of"},
      {"right of", "to the right of", "on the right side of"},
      {"in front of"},
      {"behind"},
      {"behind and to the left of", "left behind"},
      {"behind and to the right of", "right behind"},
      {"in front of and to the left of", "left in front of"},
      {"in front of and to the right of", "right in front of"}};
  for (size_t r = 0; r < kWords.size(); ++r)
    if (RelationNames()[r] == relation) return kWords[r][rng.Index(static_cast<int>(kWords[r].size()))];
  return std::string(relation);
}

// The adjectives and noun of a phrase for o saying `subset` (kShape etc.).
std::string Words(const Object& o, int subset, bool plural, Rng& rng) {
  std::string p;
  auto add = [&p](std::string_view word) { p.append(p.empty() ? "" : " ").append(word); };
  if (subset & kSize) add(Name(o.size));
  if (subset & kColor) add(Name(o.color));
  if (subset & kMaterial) add(Name(o.material));
  std::string noun = subset & kShape ? std::string(Name(o.shape)) : rng.Index(2) ? "thing" : "object";
  add(noun + (plural ? (rng.Index(3) ? "(s)" : "s") : ""));
  return p;
}

int RandomSubset(Rng& rng) {
  static constexpr int kAll[] = {0, kShape, kColor, kShape | kColor, kSize, kMaterial, kShape | kSize,
                                 kColor | kMaterial, kShape | kMaterial, kShape | kColor | kSize};
  return kAll[rng.Index(static_cast<int>(std::size(kAll)))];
}

class FamilyMaker {
 public:
  FamilyMaker(const Scene& scene, const std::vector<int>& visible, uint64_t seed)
      : scene_(scene), visible_(visible), rng_(seed) {}

  // A phrase that names o alone among the visible objects: its attributes,
  // or an ordinal; "" if the tries find none.
  std::string Name1(int o, int depth) {
    for (int tries = 0; tries < 12; ++tries) {
      std::string text;
      if (depth > 0 && rng_.Index(2)) {
        const std::string_view rel = RandomRelation();
        const int a = RandomOther(o);
        if (a < 0 || !Holds(rel, scene_.object(o), scene_.object(a))) continue;
        const std::string anchor = Name1(a, depth - 1);
        if (anchor.empty()) continue;
        text = "the " + Words(scene_.object(o), RandomSubset(rng_), false, rng_) + (rng_.Index(2) ? " that is " : " which is ") +
               RelationWords(rel, rng_) + " " + anchor;
      } else if (rng_.Index(3) == 0) {
        text = Ordinal(o, RandomSubset(rng_));
      } else {
        text = "the " + Words(scene_.object(o), RandomSubset(rng_), false, rng_);
      }
      if (!text.empty() && Names(text, o)) return text;
    }
    return "";
  }

  // "the second one of the cube(s) from left", if o is one of several.
  std::string Ordinal(int o, int subset) {
    const char* side = kSides[rng_.Index(4)];
    std::vector<int> set;
    for (int j : visible_)
      if (Fits(scene_.object(j), scene_.object(o), subset)) set.push_back(j);
    if (set.size() < 2) return "";
    std::sort(set.begin(), set.end(), [&](int a, int b) { return SideKey(scene_.object(a), side) < SideKey(scene_.object(b), side); });
    const int rank = static_cast<int>(std::find(set.begin(), set.end(), o) - set.begin()) + 1;
    if (rank > 10) return "";
    // "from left", "from the left"; behind is "from behind" or "from the back".
    const bool behind = std::string_view(side) == "behind", article = rng_.Index(2);
    const std::string from = " from " + std::string(behind ? (article ? "the back" : "behind") : (article ? "the " : "")) +
                             (behind ? "" : side);
    if (rng_.Index(2))
      return "the " + std::string(OrdinalWord(rank)) + " one of the " + Words(scene_.object(o), subset, true, rng_) + from;
    return "the " + std::string(OrdinalWord(rank)) + " " + Words(scene_.object(o), subset, false, rng_) + from;
  }

  std::string_view RandomRelation() { return RelationNames()[rng_.Index(rng_.Index(4) == 0 ? 8 : 4)]; }
  int RandomOther(int o) {
    if (visible_.size() < 2) return -1;
    int a = o;
    while (a == o) a = visible_[rng_.Index(static_cast<int>(visible_.size()))];
    return a;
  }

  // A head for t: plural with "that are", or singular with "that is".
  std::string Head(int t, bool& plural) {
    plural = rng_.Index(2);
    return Words(scene_.object(t), RandomSubset(rng_), plural, rng_);
  }
  std::string Copula(bool plural) { return plural ? " that are " : rng_.Index(2) ? " that is " : " which is "; }

  // One expression of `family` for t, or "".
  std::string Make(const std::string& family, int t) {
    bool plural = false;
    if (family == "zero_hop") return Ordinal(t, RandomSubset(rng_));
    if (family == "one_hop" || family == "two_hop" || family == "three_hop") {
      const int depth = family == "one_hop" ? 0 : family == "two_hop" ? 1 : 2;
      const int a = RandomOther(t);
      const std::string_view rel = RandomRelation();
      if (a < 0 || !Holds(rel, scene_.object(t), scene_.object(a))) return "";
      const std::string anchor = Chain(a, depth);
      if (anchor.empty()) return "";
      const std::string head = Head(t, plural);
      switch (rng_.Index(4)) {
        case 0: return "Find " + anchor + "; the " + head + Copula(plural) + RelationWords(rel, rng_) + " it";
        case 1: return "Look at " + anchor + "; the " + head + Copula(plural) + RelationWords(rel, rng_) + " it";
        case 2: return "the " + head + " " + RelationWords(rel, rng_) + " " + anchor;
        default: return "the " + head + Copula(plural) + RelationWords(rel, rng_) + " " + anchor;
      }
    }
    if (family == "same_relate") {
      static constexpr const char* kAttributes[] = {"color", "size", "shape", "material"};
      const char* attribute = kAttributes[rng_.Index(4)];
      const int a = RandomOther(t);
      if (a < 0 || AttributeOf(scene_.object(t), attribute) != AttributeOf(scene_.object(a), attribute)) return "";
      const std::string anchor = Name1(a, 0);
      if (anchor.empty()) return "";
      const std::string head = Words(scene_.object(t), RandomSubset(rng_), true, rng_);
      static constexpr const char* kLinks[] = {" of the same ", " that have the same ", " that are the same "};
      const std::string link = std::string(attribute) == "material" && rng_.Index(3) == 0 ? " made of the same "
                                                                                            : kLinks[rng_.Index(3)];
      return "any other " + head + link + attribute + " as " + anchor;
    }
    if (family == "single_and") {
      const int a = RandomOther(t), b = RandomOther(t);
      const std::string_view r1 = RandomRelation(), r2 = RandomRelation();
      if (a < 0 || a == b || !Holds(r1, scene_.object(t), scene_.object(a)) || !Holds(r2, scene_.object(t), scene_.object(b)))
        return "";
      const std::string first = Name1(a, 0), second = Name1(b, 0);
      if (first.empty() || second.empty()) return "";
      const std::string head = Head(t, plural);
      return "the " + head + (plural ? " that are " : " that is ") + (rng_.Index(2) ? "both " : "") +
             RelationWords(r1, rng_) + " " + first + " and " + RelationWords(r2, rng_) + " " + second;
    }
    if (family == "single_or") {
      const int b = RandomOther(t);
      if (b < 0) return "";
      const std::string one = Name1(t, 0), other = Name1(b, 0);
      if (one.empty() || other.empty()) return "";
      const bool first = rng_.Index(2);
      const std::string head = Words(scene_.object(t), rng_.Index(2) ? kShape : kColor, true, rng_);
      return "the " + head + " that are " + (rng_.Index(2) ? "either " : "") + (first ? one : other) + " or " +
             (first ? other : one);
    }
    return "";
  }

  // A phrase naming o with `depth` more relations after it.
  std::string Chain(int o, int depth) {
    if (depth == 0) return Name1(o, 0);
    for (int tries = 0; tries < 8; ++tries) {
      const int a = RandomOther(o);
      const std::string_view rel = RandomRelation();
      if (a < 0 || !Holds(rel, scene_.object(o), scene_.object(a))) continue;
      const std::string anchor = Chain(a, depth - 1);
      if (anchor.empty()) continue;
      const std::string text = "the " + Words(scene_.object(o), RandomSubset(rng_), false, rng_) + Copula(false) +
                               RelationWords(rel, rng_) + " " + anchor;
      if (Names(text, o)) return text;
    }
    return "";
  }

  // Whether `text` parses and names exactly o, its ordinals clear.
  bool Names(const std::string& text, int o) {
    StatusOr<DependencyTree> tree = ParseUtterance(text);
    if (!tree.ok() || tree->kind != UtteranceKind::kReferringExpression) return false;
    Truth truth(*tree, scene_, visible_);
    const std::vector<int>& den = truth.Den(tree->target);
    return den.size() == 1 && den[0] == o && truth.gap() >= kOrdinalGapM;
  }

  Rng& rng() { return rng_; }
  const Scene& scene() const { return scene_; }
  const std::vector<int>& visible() const { return visible_; }

 private:
  const Scene& scene_;
  const std::vector<int>& visible_;
  Rng rng_;
};

}  // namespace

const std::vector<std::string>& RefexpFamilies() {
  static const std::vector<std::string> families = {"zero_hop",    "one_hop",    "two_hop",  "three_hop",
                                                    "same_relate", "single_and", "single_or"};
  return families;
}

std::vector<int> TrueReferents(const DependencyTree& tree, const Scene& scene, const std::vector<int>& domain) {
  Truth truth(tree, scene, domain);
  return truth.Den(tree.target);
}

std::vector<Refexp> MakeFamilyRefexps(const Scene& scene, const std::vector<int>& visible, uint64_t seed,
                                      int per_family) {
  std::vector<Refexp> out;
  FamilyMaker maker(scene, visible, seed);
  for (const std::string& family : RefexpFamilies()) {
    int made = 0;
    for (int attempt = 0; attempt < 60 * per_family && made < per_family && !visible.empty(); ++attempt) {
      const int t = visible[maker.rng().Index(static_cast<int>(visible.size()))];
      const std::string text = maker.Make(family, t);
      if (text.empty() || !maker.Names(text, t)) continue;
      if (std::any_of(out.begin(), out.end(), [&](const Refexp& r) { return r.text == text; })) continue;
      out.push_back({text, t, family != "zero_hop", -1, family});
      ++made;
    }
  }
  return out;
}

namespace {

constexpr const char* kAttributeNames[] = {"color", "size", "shape", "material"};

// "the red cube" -> "a red cube"; "" for a phrase that is not "the" and words.
std::string Indefinite(const std::string& the_phrase) {
  if (!the_phrase.starts_with("the ") || the_phrase.find(" from ") != std::string::npos ||
      the_phrase.find(" one of ") != std::string::npos)
    return "";
  const std::string rest = the_phrase.substr(4);
  const bool vowel = !rest.empty() && std::string_view("aeiou").find(rest[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + rest;
}

std::string Capitalized(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// Questions of CLEVR's nine families, in CLEVR's phrasings and people's.
class QuestionMaker {
 public:
  explicit QuestionMaker(FamilyMaker& maker) : m_(maker), rng_(maker.rng()) {}

  // `slot` picks the kind (count, exist, query, ...) in turn.
  std::string Make(const std::string& family, int t, int slot) {
    slot_ = slot;
    if (family == "zero_hop") return ZeroHop(t);
    if (family == "one_hop" || family == "two_hop" || family == "three_hop")
      return Hops(t, family == "one_hop" ? 0 : family == "two_hop" ? 1 : 2);
    if (family == "single_and") return SingleAnd(t);
    if (family == "single_or") return SingleOr(t);
    if (family == "same_relate") return SameRelate(t);
    if (family == "comparison") return Comparison(t);
    if (family == "compare_integer") return CompareInteger(t);
    return "";
  }

 private:
  int Pick(int n) { return rng_.Index(n); }
  const Object& O(int j) const { return m_.scene().object(j); }

  // A set's words in the plural ("red cubes"); half the time of an object
  // changed in one attribute, so that some sets are empty.
  std::string Plural(int t) {
    Object o = O(t);
    if (Pick(3) == 0) o.color = static_cast<Color>(Pick(8));
    return Words(o, RandomSubset(rng_), true, rng_);
  }
  std::string Singular(int t) {
    Object o = O(t);
    if (Pick(3) == 0) o.color = static_cast<Color>(Pick(8));
    return Words(o, RandomSubset(rng_), false, rng_);
  }

  std::string Count(const std::string& set, bool there) {
    const char* lead = Pick(2) ? "How many " : "What number of ";
    return Capitalized(lead + set + (there ? " are there?" : "?"));
  }

  // Frames of a query about `phrase` ("the ... ").
  std::string Query(const std::string& phrase) {
    const std::string attribute = kAttributeNames[Pick(4)];
    const std::string a = Indefinite(phrase);
    switch (Pick(7)) {
      case 6: {  // people's yes-or-no check of a value
        const auto values = ValueNames(attribute);
        std::string value = values[Pick(static_cast<int>(values.size()))];
        if (value == "bowl") value = "cube";
        if (attribute == "shape") return Capitalized("is " + phrase + " a " + value + "?");
        if (attribute == "material" && Pick(2)) return Capitalized("is " + phrase + " made of " + value + "?");
        return Capitalized("is " + phrase + " " + value + "?");
      }
      case 0: return Capitalized("what " + attribute + " is " + phrase + "?");
      case 1: return Capitalized("what is the " + attribute + " of " + phrase + "?");
      case 2: return Capitalized(phrase + (Pick(2) ? " is what " : " has what ") + attribute + "?");
      case 3:
        if (attribute == "material") return Capitalized("what is " + phrase + " made of?");
        if (attribute == "size") return Capitalized("how big is " + phrase + "?");
        return Capitalized("what " + attribute + " is " + phrase + "?");
      case 4:
        if (!a.empty()) return "There is " + a + (Pick(2) ? "; what " + attribute + " is it?" : "; what is its " + attribute + "?");
        [[fallthrough]];
      default: return Capitalized("what " + (attribute == "color" && Pick(2) ? std::string("colour") : attribute) +
                                  " is " + phrase + "?");
    }
  }

  std::string ZeroHop(int t) {
    switch (slot_ % 3) {
      case 0:
        if (Pick(4) == 0) return Capitalized(std::string(Pick(2) ? "how many things are " : "how many objects are ") +
                                             std::string(Name(O(t).color)) + "?");
        return Count(Plural(t), true);
      case 1: return Pick(2) ? "Are there any " + Plural(t) + "?" : "Is there a " + Singular(t) + "?";
      default: {
        const std::string phrase = m_.Name1(t, 0);
        return phrase.empty() ? "" : Query(phrase);
      }
    }
  }

  // "X [that are] R ANCHOR" for a set about t, anchored `depth` hops deep;
  // `link` goes between X and R ("" for " " or " that are").
  std::string Related(int t, int depth, bool plural, std::string& anchor, std::string& rel, const char* link = "") {
    const int a = m_.RandomOther(t);
    const std::string_view r = m_.RandomRelation();
    if (a < 0) return "";
    anchor = m_.Chain(a, depth);
    if (anchor.empty()) return "";
    rel = RelationWords(r, rng_);
    const std::string head = plural ? Plural(t) : Singular(t);
    if (*link == 0) link = Pick(2) ? " " : plural ? " that are " : " that is ";
    return head + link + rel + " " + anchor;
  }

  std::string Hops(int t, int depth) {
    std::string anchor, rel;
    switch (slot_ % 3) {
      case 0: {
        const std::string set = Related(t, depth, true, anchor, rel, Pick(3) ? " are " : " that are ");
        if (set.empty()) return "";
        const std::string a = Indefinite(anchor);
        if (Pick(3) == 0 && !a.empty()) {
          const std::string head = set.substr(0, set.find(rel) - 1);
          const std::string plain = head.substr(0, head.rfind(head.ends_with(" that are") ? " that are" : " are"));
          return "There is " + a + "; " + (Pick(2) ? "how many " : "what number of ") + plain + " are " + rel + " it?";
        }
        return Count(set, false);
      }
      case 1: {
        if (Pick(2)) {
          const std::string set = Related(t, depth, true, anchor, rel);
          return set.empty() ? "" : "Are there any " + set + "?";
        }
        const std::string set = Related(t, depth, false, anchor, rel);
        return set.empty() ? "" : "Is there a " + set + "?";
      }
      default: {
        // The target itself, named by its relation.
        const int a = m_.RandomOther(t);
        const std::string_view r = m_.RandomRelation();
        if (a < 0 || !Holds(r, O(t), O(a))) return "";
        const std::string chain = m_.Chain(a, depth);
        if (chain.empty()) return "";
        return Query("the " + Words(O(t), RandomSubset(rng_), false, rng_) + (Pick(2) ? " that is " : " ") +
                     RelationWords(r, rng_) + " " + chain);
      }
    }
  }

  std::string SingleAnd(int t) {
    const int a = m_.RandomOther(t), b = m_.RandomOther(t);
    if (a < 0 || a == b) return "";
    const std::string first = m_.Name1(a, 0), second = m_.Name1(b, 0);
    if (first.empty() || second.empty()) return "";
    const std::string_view r1 = m_.RandomRelation(), r2 = m_.RandomRelation();
    const std::string relations = std::string(Pick(2) ? "both " : "") + RelationWords(r1, rng_) + " " + first +
                                  " and " + RelationWords(r2, rng_) + " " + second;
    switch (slot_ % 3) {
      case 0: return Count(Plural(t) + (Pick(2) ? " are " : " that are ") + relations, false);
      case 1: return "Is there a " + Singular(t) + " that is " + relations + "?";
      default:
        if (!Holds(r1, O(t), O(a)) || !Holds(r2, O(t), O(b))) return "";
        return Query("the " + Words(O(t), RandomSubset(rng_), false, rng_) + " that is " + relations);
    }
  }

  std::string SingleOr(int t) {
    const int b = m_.RandomOther(t);
    if (b < 0) return "";
    std::string one = Plural(t), other = Plural(b);
    if (Pick(2)) {
      std::string anchor, rel;
      one = Related(t, 0, true, anchor, rel);
      if (one.empty()) return "";
    }
    if (slot_ % 2 && Pick(2)) std::swap(one, other);
    const std::string head = Pick(2) ? (Pick(2) ? "things" : "objects") : Words(O(t), Pick(2) ? kShape : kColor, true, rng_);
    return Count(head + " are " + (Pick(2) ? "either " : "") + one + " or " + other, false);
  }

  std::string SameRelate(int t) {
    const int a = m_.RandomOther(t);
    if (a < 0) return "";
    const std::string anchor = m_.Name1(a, 0);
    if (anchor.empty()) return "";
    const std::string attribute = kAttributeNames[Pick(4)];
    switch (slot_ % 3) {
      case 0: {
        const std::string head = Pick(2) ? (Pick(2) ? "things" : "objects") : Plural(t);
        const char* link = Pick(2) ? " are the same " : Pick(2) ? " have the same " : " are there of the same ";
        return Count("other " + head + link + attribute + " as " + anchor, false);
      }
      case 1:
        if (Pick(2)) return "Is there anything else " + std::string(Pick(2) ? "of" : "that has") + " the same " + attribute + " as " + anchor + "?";
        return "Are there any other " + Plural(t) + " that have the same " + attribute + " as " + anchor + "?";
      default: {
        if (AttributeOf(O(t), attribute) != AttributeOf(O(a), attribute)) return "";
        return Query("the other " + Words(O(t), RandomSubset(rng_), false, rng_) + " that is the same " + attribute +
                     " as " + anchor);
      }
    }
  }

  std::string Comparison(int t) {
    const int b = m_.RandomOther(t);
    if (b < 0) return "";
    const std::string x = m_.Name1(t, Pick(2)), y = m_.Name1(b, 0);
    if (x.empty() || y.empty()) return "";
    const std::string attribute = kAttributeNames[slot_ % 4];
    switch (Pick(5)) {
      case 0: return Capitalized("is " + x + " the same " + attribute + " as " + y + "?");
      case 1: return Capitalized("does " + x + " have the same " + attribute + " as " + y + "?");
      case 2: return Capitalized("do " + x + " and " + y + " have the same " + attribute + "?");
      case 3:
        if (attribute == "size" && Pick(2))
          return Capitalized("is " + x + (Pick(2) ? " bigger than " : " smaller than ") + y + "?");
        return Capitalized("is the " + attribute + " of " + x + " the same as " + y + "?");
      default: {
        const std::string a = Indefinite(x);
        if (a.empty()) return Capitalized("is " + x + " the same " + attribute + " as " + y + "?");
        return "There is " + a + "; " + (Pick(2) ? "does it have the same " + attribute + " as " : "is it the same " + attribute + " as ") + y + "?";
      }
    }
  }

  std::string CompareInteger(int t) {
    const int b = m_.RandomOther(t);
    if (b < 0) return "";
    std::string x = Plural(t), y = Plural(b);
    if (Pick(3) == 0) {
      std::string anchor, rel;
      x = Related(t, 0, true, anchor, rel);
      if (x.empty()) return "";
    }
    switch (Pick(5)) {
      case 0: return "Are there more " + x + " than " + y + "?";
      case 1: return "Are there fewer " + x + " than " + y + "?";
      case 2: return "Is the number of " + x + (Pick(2) ? " greater" : " less") + " than the number of " + y + "?";
      case 3: return "Are there the same number of " + x + " and " + y + "?";
      default: return "Is the number of " + x + " the same as the number of " + y + "?";
    }
  }

  FamilyMaker& m_;
  Rng& rng_;
  int slot_ = 0;
};

}  // namespace

const std::vector<std::string>& QuestionFamilies() {
  static const std::vector<std::string> families = {"zero_hop",   "one_hop",    "two_hop",   "three_hop",
                                                    "single_and", "single_or",  "same_relate", "comparison",
                                                    "compare_integer"};
  return families;
}

std::string TrueAnswer(const Question& question, const Scene& scene, const std::vector<int>& domain) {
  std::vector<int> counts;
  std::vector<std::string> values;
  for (const DependencyTree& part : question.parts) {
    Truth truth(part, scene, domain);
    for (size_t m = 0; m < part.mentions.size(); ++m)
      if (static_cast<int>(m) != part.target && NamesOne(part, static_cast<int>(m)) &&
          truth.Den(static_cast<int>(m)).size() != 1)
        return "";
    const std::vector<int> den = truth.Den(part.target);
    if (truth.gap() < kOrdinalGapM) return "";
    counts.push_back(static_cast<int>(den.size()));
    if (AsksAboutOne(question)) {
      if (den.size() != 1) return "";
      values.emplace_back(AttributeOf(scene.object(den[0]), question.attribute));
    }
  }
  return AnswerFrom(question, counts, values);
}

std::vector<MadeQuestion> MakeQuestions(const Scene& scene, const std::vector<int>& visible, uint64_t seed,
                                        int per_family) {
  std::vector<MadeQuestion> out;
  FamilyMaker maker(scene, visible, seed);
  QuestionMaker questions(maker);
  for (const std::string& family : QuestionFamilies()) {
    int made = 0;
    for (int attempt = 0; attempt < 40 * per_family && made < per_family && visible.size() > 1; ++attempt) {
      const int t = visible[maker.rng().Index(static_cast<int>(visible.size()))];
      const std::string text = questions.Make(family, t, made);
      if (text.empty()) continue;
      StatusOr<Question> q = ParseQuestion(text);
      if (!q.ok()) continue;
      const std::string answer = TrueAnswer(*q, scene, visible);
      if (answer.empty()) continue;
      if (std::any_of(out.begin(), out.end(), [&](const MadeQuestion& m) { return m.text == text; })) continue;
      out.push_back({text, family, answer});
      ++made;
    }
  }
  return out;
}

}  // namespace els
