// Grounding on official CLEVR renders (a folder like ../shared/eval/clevr_public):
// scenes.json (CLEVR's scene file), a file of expressions (image TAB target
// TAB family TAB expression, one per line: refexps.tsv, or CLEVR-Ref+'s
// refplus.tsv) and per image NNNNNN_rgb.png, _depth.png and _camera.json
// (Blender's pixel convention). Each expression is grounded in its image from
// proposals, its words read (and its ordinals counted) as seen from the
// camera; right when it names one box and that box's centre is nearest on the
// ground to the target's 3d_coords, within 0.5.
#pragma once

#include <string>
#include <vector>

#include "repl/eval/view_fusion.h"
#include "vision/camera.h"

namespace els {

class WhatModel;
class WhereModel;

struct ClevrEval {
  int right = 0, total = 0;
  std::vector<std::string> wrong;  // "FILE:LINE: wrong: EXPRESSION"
  std::vector<std::string> families;                    // in order of first line
  std::vector<std::pair<int, int>> family_counts;       // right, total; per family
};

/// Fuses image `image` (NNNNNN_rgb.png, _depth.png, _camera.json) of `dir`
/// into `map` (cleared first); its camera, in els's pixel convention.
StatusOr<Camera> LoadClevrImage(const std::string& dir, long long image, Sensing sensing, FeatureMap& map,
                                const EvalHooks& hooks);

/// A line's fields between tabs.
std::vector<std::string> TabFields(const std::string& line);

/// `expressions` is the file's name within `dir` (or a path with a "/").
StatusOr<ClevrEval> EvaluateClevr(const std::string& dir, const std::string& expressions, Sensing sensing,
                                  const WhatModel& what, const WhereModel& where, const EvalHooks& hooks);

}  // namespace els
