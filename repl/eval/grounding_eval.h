// Referential detection on a dataset split: referring expressions made from
// each view's true scene (vision/refexps.h: the paper's two kinds, and two
// of each CLEVR-Ref+ family per view), grounded in that view alone; right
// when the box has an IoU of 0.5 or more with the target's (3D, or 2D in the
// baseline). Ambiguous or empty answers count as none given.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "repl/eval/view_fusion.h"
#include "vision/grounding.h"
#include "world/space.h"

namespace els {

class WhatModel;
class WhereModel;

struct GroundingEvalOptions {
  Space space = Space::k3d;
  Sensing sensing = Sensing::kRgbd;
  Candidates candidates = Candidates::kProposals;
};

struct GroundingTally {
  int total = 0, answered = 0, right = 0;
  double Precision() const { return answered ? static_cast<double>(right) / answered : 0; }
  double Recall() const { return total ? static_cast<double>(right) / total : 0; }
  double F1() const;
};

/// Why nothing fitted an expression: the first of these that holds.
enum class Unfitted {
  kTargetUnboxed,  // no candidate covers the target (IoU 0.5)
  kTargetPhrase,   // the target's candidate scores under D_A's threshold
  kAnchorUnboxed,  // the same two for the anchor
  kAnchorPhrase,
  kRelation,       // else D_S
};

struct GroundingEval {
  GroundingTally attributes, relations;  // the paper's kinds: expressions without and with a relation
  /// CLEVR-Ref+'s families made in els's words (MakeFamilyRefexps), in
  /// RefexpFamilies() order; right when the answer names one box, the target's.
  std::vector<GroundingTally> families;
  int ambiguous = 0, nothing_fits = 0;    // answers withheld
  std::array<int, 5> why{};               // nothing_fits by Unfitted
  int views = 0;
  GroundingTally All() const;
};

StatusOr<GroundingEval> EvaluateGrounding(const std::vector<ViewFiles>& views, const GroundingEvalOptions& options,
                                          const WhatModel& what, const WhereModel& where, const EvalHooks& hooks);

/// View invariance: one object's crops from two views 180 degrees apart (the
/// same elevation, each view fused alone by `sensing`), compared by cosine
/// similarity of the raw crop features and of D_A's word probabilities,
/// against the same for two different objects.
struct ViewInvariance {
  double features_same = 0, features_other = 0;
  double words_same = 0, words_other = 0;
  int objects = 0;  // pairs of one object's crops
};

/// Empty when no view has its partner in the list.
StatusOr<std::optional<ViewInvariance>> MeasureViewInvariance(const std::vector<ViewFiles>& views, Sensing sensing,
                                                              const WhatModel& what, const EvalHooks& hooks = {});

}  // namespace els
