// Box: an oriented 3D box that may only turn about the vertical.
//
// Metres and radians, world frame (z up; the reference viewer looks along +y,
// so left is -x and behind is +y). A plain value type.
#pragma once

#include <Eigen/Core>
#include <array>

namespace els {

struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // p_WB
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // along the box's own axes
  double yaw_rad = 0;                                      // about +z

  /// The eight corners in the world frame; bit 0 of the index picks +x, bit 1
  /// +y, bit 2 +z (in the box frame).
  std::array<Eigen::Vector3d, 8> Corners() const;
  /// The box's x and y axes in the world frame (unit vectors on the ground).
  Eigen::Vector3d AxisX() const;
  Eigen::Vector3d AxisY() const;
  double Volume() const { return 8 * half_extents.prod(); }
  /// Radius of the smallest sphere about `center` that holds the box.
  double BoundingRadius() const { return half_extents.norm(); }

  bool operator==(const Box&) const = default;
};

}  // namespace els
