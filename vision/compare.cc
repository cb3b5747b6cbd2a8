#include "vision/compare.h"

#include "vision/assignment.h"
#include "vision/proposals.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"

namespace els {

StatusOr<Comparison> CompareImagined(const FeatureMap& canvas, const std::vector<ImaginedObject>& imagined,
                                     const FeatureMap& map, const WhatGenerator& generator) {
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  if (proposals.empty()) return FailedPrecondition("the map has no proposals to compare with");
  std::vector<Eigen::VectorXf> drawn;
  for (const ImaginedObject& o : imagined) drawn.push_back(CropFeatures(canvas, o.box));
  Eigen::MatrixXd distance(drawn.size(), proposals.size());
  for (size_t j = 0; j < proposals.size(); ++j) {
    const Eigen::VectorXf seen = CropFeatures(map, proposals[j].box);
    for (size_t k = 0; k < drawn.size(); ++k) distance(k, j) = generator.Distance(imagined[k].phrase, drawn[k], seen);
  }
  const std::vector<int> match = MinCostAssignment(distance);
  Comparison out;
  out.proposals = proposals.size();
  double total = 0;
  for (size_t k = 0; k < match.size(); ++k) {
    ComparedObject c;
    c.proposal = match[k];
    if (match[k] >= 0) {
      c.distance = distance(k, match[k]);
      total += c.distance;
      ++out.matched;
    }
    out.objects.push_back(c);
  }
  out.mean_distance = out.matched ? total / out.matched : 0;
  return out;
}

}  // namespace els
