// Grounding on official CLEVR renders (a folder like ../shared/eval/clevr_public):
// scenes.json (CLEVR's scene file), refexps.tsv (image TAB target TAB kind TAB
// expression, one per line) and per image NNNNNN_rgb.png, _depth.png and
// _camera.json (Blender's pixel convention). Each expression is grounded in
// its image from proposals, its words read as seen from the camera; right
// when the box centre is nearest on the ground to the target's 3d_coords,
// within 0.5.
#pragma once

#include <string>
#include <vector>

#include "repl/eval/view_fusion.h"

namespace els {

class WhatModel;
class WhereModel;

struct ClevrEval {
  int right = 0, total = 0;
  std::vector<std::string> wrong;  // "DIR/refexps.tsv:LINE: wrong: EXPRESSION"
};

StatusOr<ClevrEval> EvaluateClevr(const std::string& dir, Sensing sensing, const WhatModel& what,
                                  const WhereModel& where, const EvalHooks& hooks);

}  // namespace els
