// Each view of a dataset split fused alone into a map, for the evaluation
// harnesses: the loop they share, with progress and Ctrl-C.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/base/status.h"
#include "repl/eval/hooks.h"
#include "vision/dataset.h"
#include "vision/feature_map.h"
#include "vision/grounding.h"
#include "vision/sensing.h"
#include "world/space.h"

namespace els {

/// Loads each view in order, fuses it alone into a fresh map (as FuseView)
/// and hands both to `visit`.
/// Interrupted when the hooks say so; the first error of a view or of
/// `visit` stops the loop.
Status FuseEachView(const std::vector<ViewFiles>& views, Sensing sensing, const std::string& label,
                    const EvalHooks& hooks, const std::function<Status(const LoadedView&, const FeatureMap&)>& visit);

/// Fuses one view into `map` (cleared first) by `sensing`: its depth, or its
/// colour lifted by the ground plane (then `depth` is not read and may be
/// empty); by `hooks.lift` when set.
Status FuseView(const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, Sensing sensing, FeatureMap& map,
                const EvalHooks& hooks);

/// A fused view's candidates (its proposals, or its scene's true boxes) and
/// what grounding reads of them: crops of the map, or in 2D the view's image
/// rectangles (ReadInImage).
struct ViewCandidates {
  std::vector<Box> boxes;
  CandidateReadings read;
};
StatusOr<ViewCandidates> ReadViewCandidates(const LoadedView& view, const FeatureMap& map, Candidates from, Space space);

/// A seed of the view's own, wherever the dataset lies: FNV-1a of its
/// objects' ground positions and its camera's position.
uint64_t ViewSeed(const LoadedView& view);

}  // namespace els
