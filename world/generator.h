// Random CLEVR-like scenes, placed by CLEVR's own rules.
//
// Each object gets a uniform shape (cube, sphere, cylinder; a bowl with
// probability `bowl_fraction`, which CLEVR never has), colour, size,
// material and yaw, and a uniform position in the square [-w, w]^2. A position
// is rejected when the object comes closer than `min_gap_m` to another (edge
// to edge, by nominal radius), when the offset to another object projects on
// a reference direction (left, right, front, behind) by less than `margin_m`
// (so that every pair has clear spatial relations), or when its box
// interpenetrates another's (exact, CGAL). After `max_tries` rejections of
// one object the whole scene starts again. Same options and seed, same scene.
#pragma once

#include <cstdint>
#include <functional>

#include "lang/base/status.h"
#include "world/scene.h"

namespace els {

struct GeneratorOptions {
  int num_objects = 6;         // 1..kMaxObjects
  double half_width_m = 3.0;   // positions in [-w, w]^2, as CLEVR
  double min_gap_m = 0.25;     // CLEVR's min_dist
  double margin_m = 0.4;       // CLEVR's margin
  int max_tries = 50;          // per object, as CLEVR
  double bowl_fraction = 0;    // share of objects that are bowls (0 = CLEVR's shapes only)
  int max_restarts = 200;      // whole-scene attempts before giving up
  std::function<bool()> interrupted;  // polled between attempts; may be empty
};

inline constexpr int kMaxObjects = 10;  // CLEVR's most; more rarely fit its rules

StatusOr<Scene> GenerateScene(const GeneratorOptions& options, uint64_t seed);

}  // namespace els
