// Labelled descriptions made by construction, to measure affordability on
// sets that nobody tuned on: each describes a CLEVR scene drawn by the
// generator (world/generator.h), every object named by its four attributes.
//
// An item of `objects` objects states, for each object after the first, its
// direction (left of, behind, left behind, ... as the relation rule says of
// the drawn layout) to each of up to `per_object` earlier objects,
// and a chain of three objects along one axis: "b right of a, c right of b,
// c right of a". Affordable items state only what holds; an impossible one
// is the same with the chain's last relation turned ("a right of c"), a
// cycle. Half are each; seeded and deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lang/base/status.h"

namespace els {

struct AffordSetOptions {
  int count = 60;
  int min_objects = 5, max_objects = 8;
  int per_object = 2;
  uint64_t seed = 0;
};

/// "affordable<TAB>text" and "impossible<TAB>text" lines, alternating.
StatusOr<std::vector<std::string>> MakeAffordSet(const AffordSetOptions& options);

}  // namespace els
