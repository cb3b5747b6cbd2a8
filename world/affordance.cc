#include "world/affordance.h"

#include <optional>

#include "world/intersection.h"
#include "world/physics.h"
#include "world/relations.h"

namespace els {
namespace {

// How many of `relations` (indices into tree.relations) the canvas satisfies
// -- directions by D_S, "in" and "on" by the relation rule -- or -1 if two
// boxes overlap (an object and its container excepted).
StatusOr<int> Satisfied(const DependencyTree& tree, const std::vector<int>& relations, const Scene& scene,
                        const WhereModel& where, double min_probability) {
  for (size_t i = 0; i < scene.size(); ++i)
    for (size_t j = i + 1; j < scene.size(); ++j)
      if (!Contains(tree, static_cast<int>(i), static_cast<int>(j)) &&
          !Contains(tree, static_cast<int>(j), static_cast<int>(i)) &&
          IouAbove(scene.object(i).box, scene.object(j).box, 0.1))
        return -1;
  int satisfied = 0;
  for (int r : relations) {
    const Relation& rel = tree.relations[r];
    const Object& subject = scene.object(tree.mentions[rel.subject].object);
    const Object& object = scene.object(tree.mentions[rel.object].object);
    if (IsStacking(rel.name)) {
      satisfied += Holds(rel.name, subject, object);
      continue;
    }
    ELS_ASSIGN_OR_RETURN(p, where.TrustedProbability(rel.name, subject.box, object.box));
    satisfied += p > min_probability;
  }
  return satisfied;
}

// The canvas after a short Bullet simulation, or nothing if it is still
// moving: what rests in or on another object must stay there (a cube on a
// sphere falls).
StatusOr<std::optional<Scene>> Settled(const Scene& scene) {
  SettleOptions options;
  options.seconds = 2;
  ELS_ASSIGN_OR_RETURN(settled, Settle(scene, options));
  if (!settled.at_rest()) return std::optional<Scene>();
  Scene result = scene;
  for (size_t i = 0; i < scene.size(); ++i) result.SetBox(i, settled.objects[i].box);
  return std::optional<Scene>(std::move(result));
}

struct Search {
  bool found = false;
  int tries = 0;
  Scene best;
  int best_satisfied = -1;
};

// Draws canvases placed by the tree restricted to `relations` until one
// satisfies all of them.
StatusOr<Search> Sample(const DependencyTree& tree, const std::vector<int>& relations, const CanvasSpace& space,
                        const AffordOptions& options) {
  DependencyTree subset = tree;
  subset.relations.clear();
  for (int r : relations) subset.relations.push_back(tree.relations[r]);
  Search search;
  for (int t = 0; t < options.max_tries && !search.found; ++t) {
    ELS_ASSIGN_OR_RETURN(canvas, space.draw(subset, options.seed * 1000003 + static_cast<uint64_t>(t)));
    ++search.tries;
    ELS_ASSIGN_OR_RETURN(satisfied, space.check(tree, relations, canvas));
    if (satisfied > search.best_satisfied) {
      search.best_satisfied = satisfied;
      search.best = canvas;
    }
    search.found = satisfied == static_cast<int>(relations.size());
  }
  return search;
}

}  // namespace

CanvasSpace Space3d(const WhereModel& where, const SizeModel& sizes, double min_probability) {
  CanvasSpace space;
  space.draw = [&where, &sizes, min_probability](const DependencyTree& tree, uint64_t seed) -> StatusOr<Scene> {
    ImagineOptions options;
    options.seed = seed;
    options.min_probability = min_probability;
    ELS_ASSIGN_OR_RETURN(canvas, Imagine(tree, where, sizes, options));
    return std::move(canvas.scene);
  };
  space.check = [&where, min_probability](const DependencyTree& tree, const std::vector<int>& relations,
                                          Scene& canvas) -> StatusOr<int> {
    ELS_ASSIGN_OR_RETURN(satisfied, Satisfied(tree, relations, canvas, where, min_probability));
    bool stacks = false;
    for (int r : relations) stacks |= IsStacking(tree.relations[r].name);
    if (satisfied < static_cast<int>(relations.size()) || !stacks) return satisfied;
    ELS_ASSIGN_OR_RETURN(settled, Settled(canvas));
    if (!settled) return 0;
    canvas = std::move(*settled);
    return Satisfied(tree, relations, canvas, where, min_probability);
  };
  return space;
}

StatusOr<Affordance> Afford(const DependencyTree& said, const CanvasSpace& space, const AffordOptions& options) {
  if (said.kind != UtteranceKind::kDescription)
    return InvalidArgument("only a description can be judged affordable");
  ELS_ASSIGN_OR_RETURN(tree, StatedScene(said));
  std::vector<int> all(tree.relations.size());
  for (size_t r = 0; r < all.size(); ++r) all[r] = static_cast<int>(r);
  ELS_ASSIGN_OR_RETURN(search, Sample(tree, all, space, options));
  Affordance result;
  result.affordable = search.found;
  result.tries = search.tries;
  result.best = search.best;
  result.best_satisfied = std::max(0, search.best_satisfied);
  if (result.affordable) return result;
  std::vector<int> conflict = all;
  for (size_t k = 0; k < conflict.size();) {
    std::vector<int> without = conflict;
    without.erase(without.begin() + static_cast<long>(k));
    ELS_ASSIGN_OR_RETURN(rest, Sample(tree, without, space, options));
    if (!rest.found) {
      conflict = std::move(without);  // still impossible without it: not needed
    } else {
      ++k;
    }
  }
  result.conflict = std::move(conflict);
  return result;
}

StatusOr<Affordance> Afford(const DependencyTree& tree, const WhereModel& where, const SizeModel& sizes,
                            const AffordOptions& options) {
  return Afford(tree, Space3d(where, sizes, options.min_probability), options);
}

}  // namespace els
