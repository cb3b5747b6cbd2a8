#include "repl/eval/afford_sets.h"

#include <algorithm>
#include <numeric>

#include "lang/lexicon.h"
#include "world/generator.h"
#include "world/random.h"
#include "world/relations.h"

namespace els {
namespace {

struct Statement {
  int subject, object;
  std::string relation;  // left, right, behind, front
};

// A direction relation that holds from a to b: a diagonal ("left-behind")
// when both axes hold and `diagonal`, else one axis, preferring `axis`
// (0: x, 1: y); "" when none holds.
std::string DirectionRelation(const Scene& scene, int a, int b, int axis, bool diagonal) {
  static const char* const kAxes[2][2] = {{"left", "right"}, {"front", "behind"}};
  std::string held[2];
  for (int k = 0; k < 2; ++k)
    for (const char* name : kAxes[k])
      if (Holds(name, scene.object(a), scene.object(b))) held[k] = name;
  if (diagonal && !held[0].empty() && !held[1].empty()) return held[0] + "-" + held[1];
  return !held[axis].empty() ? held[axis] : held[1 - axis];
}

std::string Text(const Scene& scene, const std::vector<Statement>& statements) {
  std::vector<bool> named(scene.size(), false);
  const auto phrase = [&](int k) {
    const std::string article = named[k] ? "the " : "a ";
    named[k] = true;
    return article + scene.object(k).Description();
  };
  std::string text;
  for (const Statement& s : statements) {
    if (!text.empty()) text += ", ";
    const std::string subject = phrase(s.subject);
    text += subject + " is " + std::string(RelationPhrase(s.relation)) + " " + phrase(s.object);
  }
  return text + ".";
}

bool DistinctDescriptions(const Scene& scene) {
  for (size_t i = 0; i < scene.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (scene.object(i).Description() == scene.object(j).Description()) return false;
  return true;
}

}  // namespace

StatusOr<std::vector<std::string>> MakeAffordSet(const AffordSetOptions& o) {
  if (o.min_objects < 3 || o.max_objects > kMaxObjects || o.min_objects > o.max_objects)
    return InvalidArgument("objects must be from 3 to " + std::to_string(kMaxObjects));
  Rng rng(o.seed);
  std::vector<std::string> lines;
  for (uint64_t attempt = 0; static_cast<int>(lines.size()) < o.count; ++attempt) {
    if (attempt > 100ull * static_cast<uint64_t>(o.count)) return Internal("too few scenes fit; try fewer objects");
    GeneratorOptions generator;
    generator.num_objects = o.min_objects + rng.Index(o.max_objects - o.min_objects + 1);
    StatusOr<Scene> scene = GenerateScene(generator, o.seed * 0x9E3779B97F4A7C15ULL + attempt);
    if (!scene.ok() || !DistinctDescriptions(*scene)) continue;
    const int n = static_cast<int>(scene->size());
    // The chain: three objects in order along an axis, each pair clear by the rule.
    const int axis = rng.Index(2);
    const char* const forward = axis == 0 ? "right" : "behind";
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return scene->object(a).box.center[axis] < scene->object(b).box.center[axis];
    });
    const int a = order[0], b = order[static_cast<size_t>(n / 2)], c = order.back();
    if (!Holds(forward, scene->object(b), scene->object(a)) || !Holds(forward, scene->object(c), scene->object(b)))
      continue;
    std::vector<Statement> statements = {{b, a, forward}, {c, b, forward}};
    // Each other object, in a random order, to up to per_object objects named before it.
    std::vector<int> named = {a, b, c};
    std::vector<int> rest;
    for (int k = 0; k < n; ++k)
      if (k != a && k != b && k != c) rest.push_back(k);
    for (size_t i = rest.size(); i > 1; --i) std::swap(rest[i - 1], rest[static_cast<size_t>(rng.Index(static_cast<int>(i)))]);
    bool stated = true;
    if (rest.empty()) {  // three objects: the chain's middle one also to a third side
      const std::string relation = DirectionRelation(*scene, b, a, 1 - axis, true);
      if (relation.empty()) continue;
      statements.push_back({b, a, relation});
    }
    for (int k : rest) {
      std::vector<int> earlier = named;
      for (size_t i = earlier.size(); i > 1; --i)
        std::swap(earlier[i - 1], earlier[static_cast<size_t>(rng.Index(static_cast<int>(i)))]);
      int made = 0;
      for (int j : earlier) {
        if (made == o.per_object) break;
        const std::string relation = DirectionRelation(*scene, k, j, rng.Index(2), rng.Index(2) == 1);
        if (relation.empty()) continue;
        statements.push_back({k, j, relation});
        ++made;
      }
      stated = stated && made > 0;
      named.push_back(k);
    }
    if (!stated) continue;
    const bool affordable = lines.size() % 2 == 0;
    // The chain's closing relation: c beyond a (holds) or a beyond c (a cycle).
    statements.push_back(affordable ? Statement{c, a, forward} : Statement{a, c, forward});
    lines.push_back(std::string(affordable ? "affordable" : "impossible") + "\t" + Text(*scene, statements));
  }
  return lines;
}

}  // namespace els
