// Referring expressions made from a true scene, for evaluating grounding:
// each names exactly one object, by the relation rule (world/relations.h).
//
// For each visible target: the shortest attribute phrase that only it fits
// ("the red cube"), and a relational one ("the cube left of the gray
// sphere") whose head phrase fits several objects but whose relation to a
// uniquely described visible anchor singles the target out. Deterministic.
#pragma once

#include <string>
#include <vector>

#include "world/scene.h"

namespace els {

struct Refexp {
  std::string text;
  int target = -1;      // scene object
  bool relational = false;
  int anchor = -1;      // a relational one's anchor (scene object)
};

std::vector<Refexp> MakeRefexps(const Scene& scene, const std::vector<int>& visible);

}  // namespace els
