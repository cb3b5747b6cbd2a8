// Robot: a serial arm as its URDF file describes it, read with urdfdom.
//
// The chain runs from the URDF's root link through one child joint per link
// to the last link; revolute joints become RobotJoints, and fixed joints
// fold into the next joint's origin, or into the tool frame after the last
// one (the links they lead to fold into the link before: their shapes and
// mass). Prismatic joints after the last revolute one are the hand's
// fingers; they end the branch they are on. Each kept link has its mass,
// inertia and collision boxes, cylinders and spheres, for building it in
// Bullet. Metres, radians, kilograms. A value type.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lang/base/status.h"

namespace els {

struct RobotJoint {
  std::string name;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // in the previous joint's frame, before turning
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower_rad = 0, upper_rad = 0, velocity_rad_s = 0, effort_nm = 0;
};

struct RobotShape {
  enum Kind { kBox, kCylinder, kSphere } kind = kBox;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // in its link's frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box sides; cylinder radius, length; sphere radius
};

struct RobotLink {
  std::string name;
  double mass_kg = 0;
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  // inertial frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  std::vector<RobotShape> shapes;
};

/// A finger: a link on a prismatic joint of the last link, moving along
/// `axis` (away from the tool axis as its position grows).
struct RobotFinger {
  std::string name;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // in the last link's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower_m = 0, upper_m = 0, velocity_m_s = 0, effort_n = 0;
  RobotLink link;
};

struct Robot {
  std::string name;
  std::vector<RobotLink> links;    // links[0] is the base; link i + 1 follows joint i
  std::vector<RobotJoint> joints;  // revolute joints, base to tip
  std::vector<RobotFinger> fingers;
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();  // the tool frame in the last link's frame
};

/// Reads a URDF file; errors name the file and what is wrong with it.
StatusOr<Robot> LoadUrdf(const std::string& path);

}  // namespace els
