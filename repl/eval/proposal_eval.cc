#include "repl/eval/proposal_eval.h"

#include <algorithm>

#include "vision/detection_eval.h"
#include "vision/flat_space.h"
#include "vision/proposals.h"
#include "world/intersection.h"

namespace els {
namespace {

// How many pixels of the view show object i, and the objects of its colour
// it touches in the image (what the colour lifting cannot part).
std::pair<int, std::vector<int>> SeenBeside(const LoadedView& view, int i) {
  const ImageMask& mask = view.mask;
  const uint8_t id = static_cast<uint8_t>(i + 1);
  int pixels = 0;
  std::vector<int> beside;
  auto touch = [&](int u, int v) {
    if (u < 0 || v < 0 || u >= mask.width || v >= mask.height) return;
    const int j = mask.at(u, v) - 1;
    if (j < 0 || j == i || static_cast<size_t>(j) >= view.scene.size()) return;
    if (view.scene.object(j).color != view.scene.object(i).color) return;
    if (std::find(beside.begin(), beside.end(), j + 1) == beside.end()) beside.push_back(j + 1);
  };
  for (int v = 0; v < mask.height; ++v)
    for (int u = 0; u < mask.width; ++u) {
      if (mask.at(u, v) != id) continue;
      ++pixels;
      touch(u + 1, v), touch(u - 1, v), touch(u, v + 1), touch(u, v - 1);
    }
  std::sort(beside.begin(), beside.end());
  return {pixels, beside};
}

double Recall(const std::vector<Detection>& d, int positives) {
  if (positives == 0) return 0;
  return static_cast<double>(std::count_if(d.begin(), d.end(), [](const Detection& x) { return x.true_positive; })) /
         positives;
}

}  // namespace

StatusOr<ProposalEval> EvaluateProposals(const std::vector<ViewFiles>& views, const ProposalEvalOptions& options,
                                         const EvalHooks& hooks) {
  ProposalEval out;
  std::vector<Detection> in_3d, in_2d;
  ELS_RETURN_IF_ERROR(FuseEachView(views, options.sensing, "eval proposals", hooks,
                                   [&](const LoadedView& view, const FeatureMap& map) {
    const ViewFiles& files = views[out.views];  // visited in order; `views` counts those done
    std::vector<Box> truth, truth_rects;
    for (int i : view.Visible()) {
      truth.push_back(view.scene.object(i).box);
      truth_rects.push_back(ImageRect(view.scene.object(i).box, view.camera.camera));
    }
    std::vector<Box> boxes, rects;
    std::vector<double> scores;
    for (const Proposal& p : ProposeBoxes(map)) {
      boxes.push_back(p.box);
      rects.push_back(ImageRect(p.box, view.camera.camera));
      scores.push_back(p.score);
    }
    if (options.list_misses) {
      const std::string scene_name = files.scene_dir.substr(files.scene_dir.find_last_of('/') + 1);
      const std::string elevation = files.stem.substr(files.stem.find("_el") + 1);
      for (int i : view.Visible()) {
        const Object& object = view.scene.object(i);
        double best = 0;
        for (const Box& b : boxes) best = std::max(best, Iou3d(b, object.box));
        if (best >= 0.5) continue;
        ++out.misses_by_elevation[elevation];
        auto [pixels, beside] = SeenBeside(view, i);
        out.misses.push_back({scene_name, files.stem, i + 1, object.Description(), object.box.center.x(),
                              object.box.center.y(), pixels, std::move(beside), best});
      }
    }
    const std::vector<Detection> d3 = MatchDetections(boxes, scores, truth, Iou3d, 0.5);
    const std::vector<Detection> d2 = MatchDetections(rects, scores, truth_rects, Iou2d, 0.5);
    in_3d.insert(in_3d.end(), d3.begin(), d3.end());
    in_2d.insert(in_2d.end(), d2.begin(), d2.end());
    out.objects += static_cast<int>(truth.size());
    ++out.views;
    return Status::Ok();
  }));
  out.ap_3d = AveragePrecision(in_3d, out.objects);
  out.ap_2d = AveragePrecision(in_2d, out.objects);
  out.recall_3d = Recall(in_3d, out.objects);
  out.recall_2d = Recall(in_2d, out.objects);
  out.proposals = in_3d.size();
  return out;
}

}  // namespace els
