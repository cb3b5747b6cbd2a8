// Imagination: a description's objects drawn one at a time into a 3D canvas.
//
// Objects are placed in the order they are first mentioned. The first goes
// near the origin; each next one at an offset sampled from the where
// generator G_S for a stated relation to an object already placed (the
// first such relation in the utterance); one related to nothing placed goes
// anywhere in the canvas. Whenever its box overlaps a placed box by a 3D IoU
// above `max_iou` (exact, CGAL) the offset is sampled again, up to
// `max_tries` times. Attributes the description leaves open are sampled;
// sizes are CLEVR's for the size class (the learned size model is not built).
// Seeded and deterministic.
#pragma once

#include <cstdint>

#include "lang/dependency_tree.h"
#include "lang/status.h"
#include "world/scene.h"
#include "world/where_model.h"

namespace els {

struct ImagineOptions {
  int max_tries = 50;
  double max_iou = 0.1;
  uint64_t seed = 0;
};

struct Imagination {
  Scene scene;       // object k is the tree's object k
  int samples = 0;   // offsets drawn in all
  int crowded = 0;   // objects left overlapping after max_tries
};

StatusOr<Imagination> Imagine(const DependencyTree& tree, const WhereModel& where, const ImagineOptions& options);

}  // namespace els
