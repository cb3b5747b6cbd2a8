// Imagination: a description's objects drawn one at a time into a 3D canvas.
//
// Objects are placed in the order they are first mentioned, except that a
// support or container goes before what rests on or in it. The first goes
// near the origin; each next one at an offset sampled from the where
// generator G_S for a stated relation to an object already placed (the
// first such relation in the utterance), drawn again until D_S also judges
// its other stated relations to placed objects held (at most `max_tries`
// draws; else the draw that satisfies most of them); one related to
// nothing placed goes anywhere in the canvas. "in" and "on" are not learned (CLEVR scenes have
// no bowls or stacks to learn from): an object in a bowl rests on its floor,
// one on another on its top, each near the centre at a seeded offset.
// A draw whose box overlaps a placed box by a 3D IoU above `max_iou` (exact,
// CGAL; an object's own container excepted) does not count. Shapes, size classes and sizes come from the learned
// size model; colours and materials the description leaves open are drawn
// uniformly.
// Seeded and deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "lang/dependency_tree.h"
#include "lang/base/status.h"
#include "world/random.h"
#include "world/scene.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {

struct ImagineOptions {
  int max_tries = 50;
  double max_iou = 0.1;
  double min_probability = 0.5;  // D_S above which the other relations of a draw hold
  uint64_t seed = 0;
};

struct Imagination {
  Scene scene;       // object k is the tree's object k
  int samples = 0;   // offsets drawn in all
  int crowded = 0;   // objects left overlapping after max_tries
};

/// "in" and "on": the relations placed by resting, not by G_S.
bool IsStacking(std::string_view relation);

/// Where object k is drawn: relative to a drawn object by a stated relation.
struct Anchor {
  const Relation* relation = nullptr;  // none: anywhere
  int drawn = -1;                      // the drawn object
  bool subject = true;                 // k is the relation's subject (else its object)
};

/// Resting on or in a drawn object comes first; then the first relation to a
/// drawn object (`drawn[j]`). A container is never drawn around what is
/// already drawn.
Anchor FindAnchor(const DependencyTree& tree, int k, const std::vector<bool>& drawn);

/// An object of a noun phrase: shape, size class and half-extents from the
/// size model; colour and material, if the phrase leaves them open, uniform.
/// No position or yaw yet.
Object DrawObject(const Attributes& phrase, const SizeModel& sizes, Rng& rng);

/// Whether the tree states object k is in object `container`.
bool Contains(const DependencyTree& tree, int container, int k);

StatusOr<Imagination> Imagine(const DependencyTree& tree, const WhereModel& where, const SizeModel& sizes,
                              const ImagineOptions& options);

}  // namespace els
