#include "control/table_perception.h"

#include <cmath>

#include "control/tool_control.h"
#include "vision/what_model.h"

namespace els {

HandView HandOf(const ArmWorld& world) {
  const double s = world.setup().scale_m;
  const Eigen::Isometry3d X_WT = world.ToolPose();
  HandView hand;
  hand.holding = world.held() >= 0;
  hand.tool_point = X_WT.translation() / s;
  hand.yaw = ToolYaw(X_WT);
  hand.opening = world.MaxFingerGap() / s;
  hand.palm_gap = world.PalmGap() / s;
  return hand;
}

namespace {

// Whether layer z of the map has an occupied voxel within `radius` of `xy`.
bool LayerOccupied(const FeatureMap& map, const Eigen::Vector2d& xy, double radius, int z) {
  const MapGrid& g = map.grid();
  const int reach = static_cast<int>(std::ceil(radius / g.voxel_m));
  const int cx = static_cast<int>(std::floor((xy.x() - g.min_corner.x()) / g.voxel_m));
  const int cy = static_cast<int>(std::floor((xy.y() - g.min_corner.y()) / g.voxel_m));
  for (int y = std::max(0, cy - reach); y <= std::min(g.ny - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(g.nx - 1, cx + reach); ++x) {
      const Eigen::Vector3d c = map.Center(x, y, z);
      if ((c.head<2>() - xy).norm() <= radius && map.occupied(map.Index(x, y, z))) return true;
    }
  return false;
}

}  // namespace

TableSight SeeReleased(FeatureMap& map, const Box& released) {
  TableSight sight;
  const MapGrid& g = map.grid();
  const Eigen::Vector2d xy = released.center.head<2>();
  const Eigen::Vector2d half = released.half_extents.head<2>();
  int top = -1;
  for (int z = g.nz - 1; z >= 1 && top < 0; --z)
    if (LayerOccupied(map, xy, half.minCoeff(), z)) top = z;
  if (top < 0) {
    sight.proposals = ProposeBoxes(map);
    return sight;
  }
  sight.holding = true;
  sight.held = released;
  sight.held.center.z() = g.min_corner.z() + (top + 1) * g.voxel_m - released.half_extents.z();
  sight.held_features = CropFeatures(map, sight.held);
  // Its voxels go, with no margin, so that what holds it up (a bowl's floor
  // under it, a cube's top) stays; a proposal of about its size left around
  // that point is a remnant of it.
  map.Forget(sight.held);
  for (Proposal& p : ProposeBoxes(map)) {
    const bool remnant = (p.box.center.head<2>() - xy).norm() < half.minCoeff() &&
                         p.box.half_extents.head<2>().maxCoeff() < 1.5 * half.maxCoeff() &&
                         p.box.half_extents.z() < 1.5 * released.half_extents.z();
    if (!remnant) sight.proposals.push_back(std::move(p));
  }
  return sight;
}

StatusOr<TableSight> SeeTable(FeatureMap& map, const HandView& hand) {
  TableSight sight;
  if (!hand.holding) {
    sight.proposals = ProposeBoxes(map);
    return sight;
  }
  const MapGrid& g = map.grid();
  const double opening = hand.opening;
  const Eigen::Vector3d palm = hand.tool_point + Eigen::Vector3d(0, 0, hand.palm_gap);
  const int top = std::min(g.nz - 1, static_cast<int>(std::floor((palm.z() - g.min_corner.z()) / g.voxel_m)));
  auto layer_occupied = [&](int z) { return LayerOccupied(map, palm.head<2>(), opening / 2, z); };
  const int near = static_cast<int>(std::ceil(hand.palm_gap / g.voxel_m));
  int first = -1;
  for (int z = top; z >= std::max(1, top - near) && first < 0; --z)
    if (layer_occupied(z)) first = z;
  if (first < 0) return FailedPrecondition("the camera sees nothing between the gripper's fingers");
  int last = first;
  while (last - 1 >= 1 && layer_occupied(last - 1)) --last;
  if (last == 1) return FailedPrecondition("what the gripper holds reaches down to the table: it is not lifted");
  sight.holding = true;
  const double hi = g.min_corner.z() + (first + 1) * g.voxel_m, lo = g.min_corner.z() + last * g.voxel_m;
  const double half = (hi - lo) / 2;
  sight.held.center << palm.head<2>(), (hi + lo) / 2;
  sight.held.half_extents = Eigen::Vector3d::Constant(half);
  sight.held.yaw_rad = hand.yaw;
  Box cut = sight.held;
  cut.half_extents = Eigen::Vector3d(opening / 2, opening / 2, half) + Eigen::Vector3d::Constant(g.voxel_m);
  cut.center.z() = (palm.z() + lo) / 2;
  cut.half_extents.z() = (palm.z() - lo) / 2 + g.voxel_m;
  sight.held_features = CropFeatures(map, sight.held);
  map.Forget(cut);
  sight.proposals = ProposeBoxes(map);
  return sight;
}

}  // namespace els
