#include "repl/eval/view_fusion.h"

#include "vision/ground_lifting.h"

namespace els {

Status FuseView(const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, Sensing sensing, FeatureMap& map) {
  map.Clear();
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
    ELS_RETURN_IF_ERROR(FuseView(view.rgb, view.depth, view.camera.camera, sensing, map));
    ELS_RETURN_IF_ERROR(visit(view, map));
  }
  return Status::Ok();
}

}  // namespace els
