// KinematicChain: a serial chain of revolute joints (as a URDF describes an
// arm), with forward kinematics and the positional Jacobian.
//
// Joint i sits at X_PJ (its pose in the previous joint's frame, before it
// turns) and turns by q[i] about its unit `axis`. A value type; thread-safe
// for concurrent reads.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "world/robot.h"

namespace els {

struct RevoluteJoint {
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower_rad = -3.14159;
  double upper_rad = 3.14159;
};

class KinematicChain {
 public:
  /// `X_LT`: the tool frame in the last joint's frame.
  KinematicChain(std::vector<RevoluteJoint> joints, const Eigen::Isometry3d& X_LT);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<RevoluteJoint>& joints() const { return joints_; }

  /// X_BT: the tool frame in the chain's base frame at joint angles q.
  Eigen::Isometry3d ForwardKinematics(const Eigen::VectorXd& q) const;
  /// d p_BT / d q, 3 x dof.
  Eigen::Matrix3Xd PositionJacobian(const Eigen::VectorXd& q) const;
  /// The tool's angular velocity per joint rate (each joint's axis in the
  /// base frame), 3 x dof.
  Eigen::Matrix3Xd AngularJacobian(const Eigen::VectorXd& q) const;

 private:
  // The joints' origins and axes in the base frame; returns X_BT.
  Eigen::Isometry3d Frames(const Eigen::VectorXd& q, Eigen::Matrix3Xd* origins, Eigen::Matrix3Xd* axes) const;

  std::vector<RevoluteJoint> joints_;
  Eigen::Isometry3d X_LT_;
};

/// The chain of a robot read from its URDF (world/robot.h).
KinematicChain ChainOf(const Robot& robot);

}  // namespace els
