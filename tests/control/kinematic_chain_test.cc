#include "control/kinematic_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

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

// The iiwa's URDF against poses worked out by hand: joints 0.36 m (a2),
// 0.78 m (a4) above the base, 1.386 m to the tool point between the fingers when straight.
TEST(IiwaTest, ForwardKinematicsMatchesHandComputedPoses) {
  const KinematicChain chain = ChainOf(LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value());
  ASSERT_EQ(chain.dof(), 7);
  const double quarter = std::numbers::pi / 2;
  auto tool = [&](std::initializer_list<std::pair<int, double>> angles) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    for (auto [i, a] : angles) q[i] = a;
    return chain.ForwardKinematics(q);
  };
  EXPECT_TRUE(tool({}).translation().isApprox(Eigen::Vector3d(0, 0, 1.386), 1e-12));
  EXPECT_TRUE(tool({{1, quarter}}).translation().isApprox(Eigen::Vector3d(1.026, 0, 0.36), 1e-12));
  EXPECT_TRUE(tool({{0, quarter}, {1, quarter}}).translation().isApprox(Eigen::Vector3d(0, 1.026, 0.36), 1e-12));
  EXPECT_TRUE(tool({{3, quarter}}).translation().isApprox(Eigen::Vector3d(-0.606, 0, 0.78), 1e-12));
  // Bent at a2 by 90 degrees the tool points along +x.
  EXPECT_TRUE((tool({{1, quarter}}).linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

}  // namespace
}  // namespace els
