#include "control/kinematic_chain.h"

#include "lang/base/demand.h"

namespace els {

KinematicChain::KinematicChain(std::vector<RevoluteJoint> joints, const Eigen::Isometry3d& X_LT)
    : joints_(std::move(joints)), X_LT_(X_LT) {
  for (RevoluteJoint& j : joints_) {
    ELS_DEMAND(j.axis.norm() > 0, j.axis.transpose());
    j.axis.normalize();
  }
}

Eigen::Isometry3d KinematicChain::ForwardKinematics(const Eigen::VectorXd& q) const {
  ELS_DEMAND(q.size() == dof(), q.size(), dof());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i)
    X = X * joints_[i].X_PJ * Eigen::AngleAxisd(q[i], joints_[i].axis);
  return X * X_LT_;
}

Eigen::Isometry3d KinematicChain::Frames(const Eigen::VectorXd& q, Eigen::Matrix3Xd* origins,
                                         Eigen::Matrix3Xd* axes) const {
  ELS_DEMAND(q.size() == dof(), q.size(), dof());
  origins->resize(3, dof());
  axes->resize(3, dof());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    X = X * joints_[i].X_PJ;
    origins->col(i) = X.translation();
    axes->col(i) = X.linear() * joints_[i].axis;
    X = X * Eigen::AngleAxisd(q[i], joints_[i].axis);
  }
  return X * X_LT_;
}

Eigen::Matrix3Xd KinematicChain::PositionJacobian(const Eigen::VectorXd& q) const {
  Eigen::Matrix3Xd origins, axes;
  const Eigen::Vector3d p = Frames(q, &origins, &axes).translation();
  Eigen::Matrix3Xd J(3, dof());
  for (int i = 0; i < dof(); ++i) J.col(i) = axes.col(i).cross(p - origins.col(i));
  return J;
}

Eigen::Matrix3Xd KinematicChain::AngularJacobian(const Eigen::VectorXd& q) const {
  Eigen::Matrix3Xd origins, axes;
  Frames(q, &origins, &axes);
  return axes;
}

KinematicChain ChainOf(const Robot& robot) {
  std::vector<RevoluteJoint> joints;
  for (const RobotJoint& j : robot.joints) joints.push_back({j.X_PJ, j.axis, j.lower_rad, j.upper_rad});
  return KinematicChain(std::move(joints), robot.X_LT);
}

}  // namespace els
