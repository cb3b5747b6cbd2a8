// What the robot's camera shows of its table: the box in the gripper, found
// in the feature map just under the tool, and proposals for the rest.
//
// The held object hangs in the closed fingers, centred on the tool axis: its
// box is the run of occupied voxel layers that starts between the palm and
// the tool point and goes down until a layer within the fingers' opening is empty;
// CLEVR's prior (as wide as tall) gives its width, the tool its yaw.
// Those voxels (and the fingers') are then cut out of the map, so that what
// the arm holds is not proposed as something on the table; the held box's
// crop features for D_A are taken first.
//
// After letting go, the arm looks where it did: the object it carried (its
// size known) lies under that point on whatever held it up, so an object in
// a bowl is not one proposal with the bowl.
#pragma once

#include <vector>

#include "lang/base/status.h"
#include "vision/feature_map.h"
#include "vision/proposals.h"
#include "world/arm_world.h"

namespace els {

struct TableSight {
  bool holding = false;             // `held` is what the hand holds (SeeReleased: what it let go)
  Box held;                         // scene units
  Eigen::VectorXf held_features;    // its D_A crop features, taken before the cut
  std::vector<Proposal> proposals;  // of everything else
};

/// Where the hand is, in scene units.
struct HandView {
  bool holding = false;  // the fingers feel something between them
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();
  double yaw = 0;
  double opening = 0;   // the fingers' widest gap
  double palm_gap = 0;  // the palm's height over the tool point
};

/// The hand as the arm knows it: its joints and what its fingers feel.
HandView HandOf(const ArmWorld& world);

/// What the map shows; when the hand holds something, its box, which is
/// then forgotten in `map`.
StatusOr<TableSight> SeeTable(FeatureMap& map, const HandView& hand);

/// What the map shows after the hand let go of `released` (scene units: its
/// size and yaw, the x, y where the hand opened): `held` is that box with its
/// top at the highest occupied layer within its width there, then forgotten
/// in `map` (remnants of it are not proposed). holding is false when nothing
/// is there.
TableSight SeeReleased(FeatureMap& map, const Box& released);

}  // namespace els
