#include "vision/refexps.h"

#include "lang/lexicon.h"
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
    if (const int subset = Unique(scene, t)) refexps.push_back({Phrase(target, subset), t, false, -1});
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
          if (relation == "in" || relation == "on" || !Holds(relation, target, scene.object(a))) continue;
          int holding = 0;
          for (size_t o = 0; o < scene.size(); ++o)
            holding += static_cast<int>(o) != a && Fits(scene.object(o), target, head) &&
                       Holds(relation, scene.object(o), scene.object(a));
          if (holding != 1) continue;
          refexps.push_back({Phrase(target, head) + " " + std::string(RelationPhrase(relation)) + " " +
                                 Phrase(scene.object(a), anchor),
                             t, true, a});
          done = true;
          break;
        }
      }
      if (done) break;
    }
  }
  return refexps;
}

}  // namespace els
