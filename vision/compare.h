// Compare: an imagined scene against a perceived map. Each imagined object's
// crop of its canvas (G_A's appearance, painted) is set against the crops of
// the map's proposals; every imagined object gets a different proposal at
// the least total distance over the parts its phrase states (in units of
// the features' spread; the Hungarian method, vision/assignment.h).
#pragma once

#include <vector>

#include "lang/base/status.h"
#include "vision/feature_map.h"
#include "lang/dependency_tree.h"
#include "world/box.h"

namespace els {

class WhatGenerator;

struct ImaginedObject {
  Attributes phrase;  // the noun phrase that described it
  Box box;            // where the canvas has it
};

struct ComparedObject {
  int proposal = -1;  // 0-based into the map's proposals; -1: none left
  double distance = 0;
};

struct Comparison {
  std::vector<ComparedObject> objects;  // one per imagined object
  size_t proposals = 0;                 // the map's
  double mean_distance = 0;             // over the matched objects
  int matched = 0;
};

/// FailedPrecondition when the map has no proposals.
StatusOr<Comparison> CompareImagined(const FeatureMap& canvas, const std::vector<ImaginedObject>& imagined,
                                     const FeatureMap& map, const WhatGenerator& generator);

}  // namespace els
