// Affordability: can the scene a description states exist?
//
// A canvas is imagined (world/imagination.h): each object placed by its first
// relation to an object already placed. Every stated direction is then
// checked with the where classifier D_S (probability above min_probability), "in" and
// "on" with the relation rule (world/relations.h), and no two boxes may
// overlap by a 3D IoU above 0.1 (an object in a bowl excepted). A canvas
// with "in" or "on" that passes is then simulated for 2 s with Bullet and
// checked again as it settled: a stack must stand and be at rest. Canvases are drawn again, up to
// `max_tries`; the description is affordable as soon as one satisfies
// everything, impossible when none does. For an impossible one, a minimal
// conflicting subset of the stated relations is found by deletion: drop each
// relation in turn and keep it dropped while the rest stay impossible.
// Seeded and deterministic.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "world/imagination.h"
#include "world/where_model.h"

namespace els {

struct AffordOptions {
  int max_tries = 200;   // canvases per judgement
  // A direction holds when D_S gives it more than this: a margin above 0.5,
  // so that "a left of b" and "b left of a" cannot both hold where D_S is
  // unsure, however many canvases are drawn.
  double min_probability = 0.7;
  uint64_t seed = 0;
};

struct Affordance {
  bool affordable = false;
  int tries = 0;                 // canvases drawn for the verdict
  Scene best;                    // the canvas that satisfied most relations
  int best_satisfied = 0;
  std::vector<int> conflict;     // impossible: a minimal conflicting subset (relation indices)
};

/// How canvases are drawn and checked: in 3D here, in the reference image
/// for the 2D baseline (vision/flat_space.h).
struct CanvasSpace {
  /// A canvas of `tree` (whose relations may be a subset of the stated ones).
  std::function<StatusOr<Scene>(const DependencyTree& tree, uint64_t seed)> draw;
  /// How many of `relations` (indices into tree.relations) the canvas
  /// satisfies, or -1 if it is not a valid canvas; may update the canvas.
  std::function<StatusOr<int>(const DependencyTree& tree, const std::vector<int>& relations, Scene& canvas)> check;
};

/// The 3D canvas described above; the models must outlive it.
CanvasSpace Space3d(const WhereModel& where, const SizeModel& sizes, double min_probability);

StatusOr<Affordance> Afford(const DependencyTree& tree, const CanvasSpace& space, const AffordOptions& options);
StatusOr<Affordance> Afford(const DependencyTree& tree, const WhereModel& where, const SizeModel& sizes,
                            const AffordOptions& options);

}  // namespace els
