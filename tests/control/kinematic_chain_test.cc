#include "control/kinematic_chain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace els {
namespace {

// A planar arm in the x-y plane: links of 1.0 and 0.5 m, joints about z.
KinematicChain Planar() {
  RevoluteJoint shoulder, elbow;
  elbow.X_PJ.translation() = Eigen::Vector3d(1.0, 0, 0);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0.5, 0, 0);
  return KinematicChain({shoulder, elbow}, tool);
}

TEST(KinematicChainTest, ForwardKinematicsMatchesHandComputedPoses) {
  const KinematicChain arm = Planar();
  for (double a : {0.0, 0.3, -1.2}) {
    for (double b : {0.0, 0.7, 2.0}) {
      Eigen::VectorXd q(2);
      q << a, b;
      const Eigen::Vector3d p = arm.ForwardKinematics(q).translation();
      EXPECT_NEAR(p.x(), std::cos(a) + 0.5 * std::cos(a + b), 1e-12);
      EXPECT_NEAR(p.y(), std::sin(a) + 0.5 * std::sin(a + b), 1e-12);
      EXPECT_NEAR(p.z(), 0, 1e-12);
    }
  }
}

TEST(KinematicChainTest, JacobianMatchesFiniteDifferences) {
  RevoluteJoint j0, j1, j2;
  j1.X_PJ.translation() = Eigen::Vector3d(0, 0, 0.3);
  j1.axis = Eigen::Vector3d(0, 1, 0);
  j2.X_PJ.translation() = Eigen::Vector3d(0.4, 0, 0.1);
  j2.axis = Eigen::Vector3d(1, 1, 0);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0.2, 0.1, 0);
  const KinematicChain chain({j0, j1, j2}, tool);
  Eigen::VectorXd q(3);
  q << 0.3, -0.8, 1.1;
  const Eigen::Matrix3Xd J = chain.PositionJacobian(q);
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd hi = q, lo = q;
    hi[i] += 1e-6;
    lo[i] -= 1e-6;
    const Eigen::Vector3d fd =
        (chain.ForwardKinematics(hi).translation() - chain.ForwardKinematics(lo).translation()) / 2e-6;
    EXPECT_TRUE(fd.isApprox(J.col(i), 1e-6)) << i;
  }
}

}  // namespace
}  // namespace els
