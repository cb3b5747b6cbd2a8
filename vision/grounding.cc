#include "vision/grounding.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vision/detection_eval.h"
#include "vision/flat_space.h"

namespace els {

Box AsSeenFrom(const Box& box, const Camera& camera) {
  const Eigen::Vector3d forward = camera.X_WC.linear().col(2);
  const double turn = std::numbers::pi / 2 - std::atan2(forward.y(), forward.x());
  Box turned = box;
  turned.center = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * box.center;
  turned.yaw_rad = box.yaw_rad + turn;
  return turned;
}

StatusOr<Grounding> GroundInImage(const DependencyTree& tree, const std::vector<Box>& candidates, const Camera& camera,
                                  const ImageRgb8& rgb, const WhatModel& what, const WhereModel& where,
                                  std::vector<Box>& rects) {
  if (rgb.width != camera.width || rgb.height != camera.height)
    return InvalidArgument("the image does not match the camera");
  rects.clear();
  std::vector<Box> flat;
  std::vector<Eigen::VectorXf> features;
  for (const Box& box : candidates) {
    rects.push_back(ImageRect(box, camera));
    flat.push_back(FlatFromPixels(rects.back(), camera));
    features.push_back(ImageCropFeatures(rgb, rects.back()));
  }
  return Ground(tree, flat, features, what, where, GroundingOptions{});
}

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates, const FeatureMap& map,
                           const WhatModel& what, const WhereModel& where, const GroundingOptions& options) {
  std::vector<Eigen::VectorXf> features;
  for (const Box& box : candidates) features.push_back(CropFeatures(map, box));
  return Ground(tree, candidates, features, what, where, options);
}

StatusOr<Grounding> Ground(const DependencyTree& tree, const std::vector<Box>& candidates,
                           const std::vector<Eigen::VectorXf>& features, const WhatModel& what, const WhereModel& where,
                           const GroundingOptions& options) {
  if (features.size() != candidates.size()) return InvalidArgument("one feature vector per candidate");
  if (tree.kind != UtteranceKind::kReferringExpression)
    return InvalidArgument("only a referring expression can be grounded");
  const int k = static_cast<int>(tree.objects.size()), n = static_cast<int>(candidates.size());
  Grounding result;
  result.referent = tree.mentions[tree.target].object;
  // Unary scores, objects x candidates.
  std::vector<std::vector<double>> unary(static_cast<size_t>(k), std::vector<double>(static_cast<size_t>(n)));
  for (int j = 0; j < n; ++j) {
    for (int o = 0; o < k; ++o) {
      ELS_ASSIGN_OR_RETURN(p, what.Score(tree.objects[o].attributes, features[j]));
      unary[o][j] = p;
    }
  }
  std::vector<Box> seen = candidates;
  if (options.view)
    for (Box& b : seen) b = AsSeenFrom(b, *options.view);
  // Depth-first over injective assignments, objects in order.
  std::vector<Assignment> all;
  Assignment current;
  current.boxes.assign(static_cast<size_t>(k), -1);
  std::vector<bool> used(static_cast<size_t>(n), false);
  std::function<Status(int)> search = [&](int o) -> Status {
    if (o == k) {
      Assignment a = current;
      a.score = 1;
      for (int i = 0; i < k; ++i) {
        a.unary.push_back(unary[i][a.boxes[i]]);
        a.score *= a.unary.back();
      }
      for (const Relation& r : tree.relations) {
        ELS_ASSIGN_OR_RETURN(p, where.Probability(r.name, seen[a.boxes[tree.mentions[r.subject].object]],
                                                  seen[a.boxes[tree.mentions[r.object].object]]));
        a.pairwise.push_back(p);
        a.score *= p;
        if (p < options.min_pairwise) return Status::Ok();
      }
      all.push_back(std::move(a));
      return Status::Ok();
    }
    for (int j = 0; j < n; ++j) {
      if (used[j] || unary[o][j] < options.min_unary) continue;
      used[j] = true;
      current.boxes[o] = j;
      ELS_RETURN_IF_ERROR(search(o + 1));
      used[j] = false;
    }
    return Status::Ok();
  };
  ELS_RETURN_IF_ERROR(search(0));
  std::stable_sort(all.begin(), all.end(), [](const Assignment& a, const Assignment& b) { return a.score > b.score; });
  // The best assignment for each distinct referent box, best first.
  for (const Assignment& a : all) {
    const bool seen_referent = std::any_of(result.ranked.begin(), result.ranked.end(), [&](const Assignment& r) {
      return r.boxes[result.referent] == a.boxes[result.referent];
    });
    if (!seen_referent) result.ranked.push_back(a);
    if (result.ranked.size() == 5) break;
  }
  result.ambiguous = result.ranked.size() > 1 && result.ranked[1].score >= options.tie_ratio * result.ranked[0].score;
  return result;
}

}  // namespace els
