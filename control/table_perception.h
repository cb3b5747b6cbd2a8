// What the robot's camera shows of its table: the box in the gripper, found
// in the feature map just under the tool, and proposals for the rest.
//
// The held object hangs in the closed fingers, centred on the tool axis: its
// box is the run of occupied voxel layers that starts within 3 cm under the
// tool point and goes down until a layer within the fingers' opening is
// empty; CLEVR's prior (as wide as tall) gives its width, the tool its yaw.
// Those voxels (and the fingers') are then cut out of the map, so that what
// the arm holds is not proposed as something on the table; the held box's
// crop features for D_A are taken first.
#pragma once

#include <vector>

#include "lang/base/status.h"
#include "vision/feature_map.h"
#include "vision/proposals.h"

namespace els {

struct TableSight {
  Box held;                         // scene units
  Eigen::VectorXf held_features;    // its D_A crop features, taken before the cut
  std::vector<Proposal> proposals;  // of everything else
};

/// `tool_point` and `opening` in scene units; forgets the held box in `map`.
StatusOr<TableSight> SeeTable(FeatureMap& map, const Eigen::Vector3d& tool_point, double tool_yaw, double opening);

}  // namespace els
