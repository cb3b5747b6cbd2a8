#include "repl/eval/view_fusion.h"

#include <cmath>

#include "vision/ground_lifting.h"
#include "vision/proposals.h"

namespace els {

Status FuseView(const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, Sensing sensing, FeatureMap& map,
                const EvalHooks& hooks) {
  map.Clear();
  if (hooks.lift) return hooks.lift(rgb, sensing == Sensing::kRgb ? ImageDepth() : depth, camera, map);
  if (sensing == Sensing::kRgb) return FuseFromGround(map, rgb, camera).status();
  return map.Fuse(rgb, depth, camera);
}

Status FuseEachView(const std::vector<ViewFiles>& views, Sensing sensing, const std::string& label,
                    const EvalHooks& hooks, const std::function<Status(const LoadedView&, const FeatureMap&)>& visit) {
  FeatureMap map;
  for (size_t v = 0; v < views.size(); ++v) {
    if (hooks.Interrupted()) return Interrupted();
    if (hooks.progress) hooks.progress(label, static_cast<int>(v), static_cast<int>(views.size()));
    ELS_ASSIGN_OR_RETURN(view, LoadView(views[v]));
    ELS_RETURN_IF_ERROR(FuseView(view.rgb, view.depth, view.camera.camera, sensing, map, hooks));
    ELS_RETURN_IF_ERROR(visit(view, map));
  }
  return Status::Ok();
}

StatusOr<ViewCandidates> ReadViewCandidates(const LoadedView& view, const FeatureMap& map, Candidates from, Space space) {
  ViewCandidates out;
  if (from == Candidates::kTrueBoxes) {
    for (const Object& o : view.scene.objects()) out.boxes.push_back(o.box);
  } else {
    for (const Proposal& p : ProposeBoxes(map)) out.boxes.push_back(p.box);
  }
  if (space == Space::k2d) {
    ELS_ASSIGN_OR_RETURN(in_image, ReadInImage(out.boxes, view.camera.camera, view.rgb));
    out.read = std::move(in_image);
  } else {
    out.read = ReadInMap(out.boxes, map);
  }
  return out;
}

uint64_t ViewSeed(const LoadedView& view) {
  uint64_t seed = 1469598103934665603ull;
  auto mix = [&seed](double v) { seed = (seed ^ static_cast<uint64_t>(std::llround(v * 1e4))) * 1099511628211ull; };
  for (const Object& o : view.scene.objects()) mix(o.box.center.x()), mix(o.box.center.y());
  for (int k = 0; k < 3; ++k) mix(view.camera.camera.X_WC.translation()[k]);
  return seed;
}

}  // namespace els
