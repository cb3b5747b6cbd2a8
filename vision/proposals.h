// 3D proposals: category-agnostic, amodal boxes of the objects a feature
// map holds, with a score.
//
// Occupied voxels above the floor layer are grouped into 26-connected
// components (fewer than `min_voxels` are dropped as noise). Each becomes a
// box by CLEVR's shape prior: objects rest on the ground and are as wide as
// they are tall, so the half-extents are half the component's top height
// and only the centre and yaw are unknown. The hidden back is completed by
// that prior: among yaws 0..75 degrees (a box looks the same every 90) the
// centre must keep every seen cell of the component's footprint inside the
// box, and of those places the one with the fewest cells seen free within
// radius r of it at mid-height (any CLEVR shape fills that disc), or within
// 0.85 r at three quarters of its height (a nearer object may hide the
// middle but not the top), wins.
// Score: the fraction of that disc not seen free, damped for small
// components. A component whose footprint is over 1.6 times wider than its
// height (no CLEVR shape is: a cube's diagonal is 1.41) is a bowl: round,
// as wide as its footprint's longest side, centred where a circle that
// wide best fits its cells (its back may be hidden), as high as its top.
// So is one whose footprint
// cells lie on an arc of a circle (a quarter turn or more, as wide as the
// component is high): a rim partly hidden. A bowl's thin rim seen at a
// grazing angle breaks into arcs, so two such wide components within 6
// cells of each other whose joint footprint is near square are joined
// first. Objects that touch make one component as wide as a bowl's: its
// footprint is eroded a cell at a time (up to 6), and if it parts into pieces
// each narrow enough for one object (grown back through the footprint, each
// of min_voxels or more), each is a component. Objects do not interpenetrate, so
// a box that overlaps a better-scoring one by a 3D IoU above 0.1 is dropped
// as a fragment of it.
// In a map whose every view came with the shapes it was lifted into ("load
// rgb"), those shapes' boxes are the proposals instead, scored by how well
// each fitted (the lifting placed each amodal box; the voxels only blur it),
// and suppressed alike. Deterministic; thread-safe.
#pragma once

#include <vector>

#include "vision/feature_map.h"
#include "world/box.h"

namespace els {

struct ProposalOptions {
  int min_voxels = 30;
};

struct Proposal {
  Box box;
  double score = 0;  // in (0, 1]
  int voxels = 0;    // occupied voxels of its component (of a lifted shape: in its box)
};

/// Proposals in order of decreasing score.
std::vector<Proposal> ProposeBoxes(const FeatureMap& map, const ProposalOptions& options = {});

}  // namespace els
