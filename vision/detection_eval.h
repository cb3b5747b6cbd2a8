// Scoring detections against ground truth: greedy matching and average
// precision (the PASCAL VOC measure: area under the precision-recall curve
// with precision made monotone).
#pragma once

#include <functional>
#include <vector>

#include "vision/camera.h"
#include "world/box.h"

namespace els {

struct Detection {
  double score = 0;
  bool true_positive = false;
};

/// Matches `boxes` (best score first) to `truth`: each takes the unmatched
/// truth box of highest overlap, if that overlap is at least `threshold`.
std::vector<Detection> MatchDetections(const std::vector<Box>& boxes, const std::vector<double>& scores,
                                       const std::vector<Box>& truth,
                                       const std::function<double(const Box&, const Box&)>& overlap,
                                       double threshold);

/// Average precision of detections pooled over images, given how many
/// truth boxes there were in all.
double AveragePrecision(std::vector<Detection> detections, int positives);

/// The bounding rectangle of a box's projected corners in pixels, as a
/// flat box (centre (u, v, 0), half-extents (w/2, h/2, 0)) for Iou2d.
Box ImageRect(const Box& box, const Camera& camera);

}  // namespace els
