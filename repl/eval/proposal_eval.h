// AP at IoU 0.5 of the 3D proposals from single views of a dataset split:
// in 3D, and projected into each view as 2D rectangles.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "repl/eval/view_fusion.h"

namespace els {

struct ProposalEvalOptions {
  Sensing sensing = Sensing::kRgbd;
  bool list_misses = false;  // fill ProposalEval::misses
};

/// An object in view that no proposal overlaps at a 3D IoU of 0.5.
struct ProposalMiss {
  std::string scene, view;  // "000812", "az030_el40"
  int object = 0;           // 1-based, as "scene show" numbers it
  std::string description;
  double x = 0, y = 0;      // its centre on the ground
  int pixels = 0;           // of it in the view's mask
  std::vector<int> beside;  // objects of its colour it touches in the image (1-based)
  double best_iou = 0;
};

struct ProposalEval {
  double ap_3d = 0, ap_2d = 0;
  double recall_3d = 0, recall_2d = 0;
  int views = 0, objects = 0;  // objects in view, summed over the views
  size_t proposals = 0;
  std::vector<ProposalMiss> misses;
  std::map<std::string, int> misses_by_elevation;  // "el12" -> count
};

StatusOr<ProposalEval> EvaluateProposals(const std::vector<ViewFiles>& views, const ProposalEvalOptions& options,
                                         const EvalHooks& hooks);

}  // namespace els
