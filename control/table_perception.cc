#include "control/table_perception.h"

#include <cmath>

#include "vision/what_model.h"

namespace els {

StatusOr<TableSight> SeeTable(FeatureMap& map, const Eigen::Vector3d& tool_point, double tool_yaw, double opening) {
  const MapGrid& g = map.grid();
  const int reach = static_cast<int>(std::ceil(opening / 2 / g.voxel_m));
  const int cx = static_cast<int>(std::floor((tool_point.x() - g.min_corner.x()) / g.voxel_m));
  const int cy = static_cast<int>(std::floor((tool_point.y() - g.min_corner.y()) / g.voxel_m));
  const int top = std::min(g.nz - 1, static_cast<int>(std::floor((tool_point.z() - g.min_corner.z()) / g.voxel_m)));
  auto layer_occupied = [&](int z) {
    for (int y = std::max(0, cy - reach); y <= std::min(g.ny - 1, cy + reach); ++y)
      for (int x = std::max(0, cx - reach); x <= std::min(g.nx - 1, cx + reach); ++x) {
        const Eigen::Vector3d c = map.Center(x, y, z);
        if ((c.head<2>() - tool_point.head<2>()).norm() <= opening / 2 && map.occupied(map.Index(x, y, z)))
          return true;
      }
    return false;
  };
  const int near = static_cast<int>(std::ceil(0.3 / g.voxel_m));
  int first = -1;
  for (int z = top; z >= std::max(1, top - near) && first < 0; --z)
    if (layer_occupied(z)) first = z;
  if (first < 0) return FailedPrecondition("the camera sees nothing between the gripper's fingers");
  int last = first;
  while (last - 1 >= 1 && layer_occupied(last - 1)) --last;
  if (last == 1) return FailedPrecondition("what the gripper holds reaches down to the table: it is not lifted");
  TableSight sight;
  const double hi = g.min_corner.z() + (first + 1) * g.voxel_m, lo = g.min_corner.z() + last * g.voxel_m;
  const double half = (hi - lo) / 2;
  sight.held.center << tool_point.head<2>(), (hi + lo) / 2;
  sight.held.half_extents = Eigen::Vector3d::Constant(half);
  sight.held.yaw_rad = tool_yaw;
  Box cut = sight.held;
  cut.half_extents = Eigen::Vector3d(opening / 2, opening / 2, half) + Eigen::Vector3d::Constant(g.voxel_m);
  cut.center.z() = (tool_point.z() + lo) / 2;
  cut.half_extents.z() = (tool_point.z() - lo) / 2 + g.voxel_m;
  sight.held_features = CropFeatures(map, sight.held);
  map.Forget(cut);
  sight.proposals = ProposeBoxes(map);
  return sight;
}

}  // namespace els
