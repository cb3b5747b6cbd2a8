#include "vision/detection_eval.h"

#include <algorithm>
#include <limits>

namespace els {

std::vector<Detection> MatchDetections(const std::vector<Box>& boxes, const std::vector<double>& scores,
                                       const std::vector<Box>& truth,
                                       const std::function<double(const Box&, const Box&)>& overlap,
                                       double threshold) {
  std::vector<bool> taken(truth.size(), false);
  std::vector<Detection> detections;
  for (size_t i = 0; i < boxes.size(); ++i) {
    double best = threshold;
    int match = -1;
    for (size_t t = 0; t < truth.size(); ++t) {
      if (taken[t]) continue;
      const double o = overlap(boxes[i], truth[t]);
      if (o >= best) best = o, match = static_cast<int>(t);
    }
    if (match >= 0) taken[match] = true;
    detections.push_back({scores[i], match >= 0});
  }
  return detections;
}

double AveragePrecision(std::vector<Detection> detections, int positives) {
  if (positives <= 0) return 0;
  std::stable_sort(detections.begin(), detections.end(),
                   [](const Detection& a, const Detection& b) { return a.score > b.score; });
  std::vector<double> precision, recall;
  int tp = 0;
  for (size_t i = 0; i < detections.size(); ++i) {
    tp += detections[i].true_positive;
    precision.push_back(static_cast<double>(tp) / (i + 1));
    recall.push_back(static_cast<double>(tp) / positives);
  }
  for (size_t i = precision.size(); i-- > 1;) precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double ap = 0, last_recall = 0;
  for (size_t i = 0; i < precision.size(); ++i) {
    ap += (recall[i] - last_recall) * precision[i];
    last_recall = recall[i];
  }
  return ap;
}

Box ImageRect(const Box& box, const Camera& camera) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (const Eigen::Vector3d& corner : box.Corners()) {
    const Eigen::Vector3d p = camera.Project(corner);
    low = low.cwiseMin(p.head<2>());
    high = high.cwiseMax(p.head<2>());
  }
  low = low.cwiseMax(Eigen::Vector2d::Zero());
  high = high.cwiseMin(Eigen::Vector2d(camera.width, camera.height));
  Box rect;
  rect.center << (low + high) / 2, 0;
  rect.half_extents << ((high - low) / 2).cwiseMax(0.0), 0;
  return rect;
}

}  // namespace els
