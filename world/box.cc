#include "world/box.h"

#include <cmath>

namespace els {

Eigen::Vector3d Box::AxisX() const { return {std::cos(yaw_rad), std::sin(yaw_rad), 0}; }
Eigen::Vector3d Box::AxisY() const { return {-std::sin(yaw_rad), std::cos(yaw_rad), 0}; }

std::array<Eigen::Vector3d, 8> Box::Corners() const {
  const Eigen::Vector3d ax = AxisX() * half_extents.x();
  const Eigen::Vector3d ay = AxisY() * half_extents.y();
  const Eigen::Vector3d az(0, 0, half_extents.z());
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = center + ((i & 1) ? ax : -ax) + ((i & 2) ? ay : -ay) + ((i & 4) ? az : -az);
  }
  return corners;
}

}  // namespace els
