#include "control/ik.h"

#include <gtest/gtest.h>

#include <string>

#include "world/random.h"

#include <cmath>

namespace els {
namespace {

// A 3-joint arm: yaw at the base, then pitch, pitch; links 0.5 and 0.4 m.
KinematicChain Arm() {
  RevoluteJoint yaw, shoulder, elbow;
  shoulder.X_PJ.translation() = Eigen::Vector3d(0, 0, 0.3);
  shoulder.axis = Eigen::Vector3d(0, 1, 0);
  shoulder.lower_rad = -2.0;
  shoulder.upper_rad = 2.0;
  elbow.X_PJ.translation() = Eigen::Vector3d(0.5, 0, 0);
  elbow.axis = Eigen::Vector3d(0, 1, 0);
  elbow.lower_rad = -2.5;
  elbow.upper_rad = 2.5;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0.4, 0, 0);
  return KinematicChain({yaw, shoulder, elbow}, tool);
}

TEST(IkTest, ReachesTargetsAcrossTheWorkspaceWithinAMillimetre) {
  const KinematicChain arm = Arm();
  int reached = 0;
  for (double r : {0.3, 0.5, 0.7, 0.85}) {
    for (double angle : {-2.5, -1.0, 0.0, 1.5, 3.0}) {
      for (double z : {0.0, 0.3, 0.6}) {
        const Eigen::Vector3d target(r * std::cos(angle), r * std::sin(angle), z);
        if ((target - Eigen::Vector3d(0, 0, 0.3)).norm() > 0.88) continue;  // out of reach
        StatusOr<IkSolution> s = SolvePositionIk(arm, target, Eigen::VectorXd::Constant(3, 0.1));
        ASSERT_TRUE(s.ok()) << s.status().message();
        EXPECT_LT(s->error_m, 1e-3);
        EXPECT_LT((arm.ForwardKinematics(s->q).translation() - target).norm(), 1e-3);
        for (int i = 0; i < 3; ++i) {
          EXPECT_GE(s->q[i], arm.joints()[i].lower_rad);
          EXPECT_LE(s->q[i], arm.joints()[i].upper_rad);
        }
        ++reached;
      }
    }
  }
  EXPECT_GT(reached, 40);
}

TEST(IkTest, OutOfReachTargetFailsWithTheClosestApproach) {
  StatusOr<IkSolution> s = SolvePositionIk(Arm(), Eigen::Vector3d(2, 0, 0.3), Eigen::VectorXd::Zero(3));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.status().message(), "target (2.000, 0.000, 0.300) is out of reach: the closest pose found is 1100.0 mm away");
}

TEST(IkTest, JointLimitsAreRespected) {
  // Reaching straight back needs the joint past its limit, so it fails.
  RevoluteJoint shoulder;
  shoulder.lower_rad = -0.5;
  shoulder.upper_rad = 0.5;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(1, 0, 0);
  const KinematicChain one({shoulder}, tool);
  StatusOr<IkSolution> s = SolvePositionIk(one, Eigen::Vector3d(-1, 0, 0), Eigen::VectorXd::Zero(1));
  EXPECT_FALSE(s.ok());
  StatusOr<IkSolution> ok = SolvePositionIk(one, Eigen::Vector3d(std::cos(0.4), std::sin(0.4), 0),
                                            Eigen::VectorXd::Zero(1));
  ASSERT_TRUE(ok.ok());
  EXPECT_NEAR(ok->q[0], 0.4, 1e-4);
}

TEST(IkTest, SeedOfTheWrongSizeIsACallerError) {
  EXPECT_EQ(SolvePositionIk(Arm(), Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2)).status().code(),
            StatusCode::kInvalidArgument);
}

// The iiwa from its URDF: targets across the workspace (tool positions of
// seeded random postures within the limits) reached within 1 mm, from the
// straight posture, with every joint inside its limits.
TEST(IkTest, TheIiwaReachesTargetsAcrossItsWorkspace) {
  const KinematicChain chain = ChainOf(LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value());
  Rng rng(11);
  IkOptions options;
  options.tolerance_m = 1e-3;
  for (int t = 0; t < 25; ++t) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(chain.joints()[i].lower_rad, chain.joints()[i].upper_rad) * 0.8;
    const Eigen::Vector3d target = chain.ForwardKinematics(q).translation();
    StatusOr<IkSolution> s = SolvePositionIk(chain, target, Eigen::VectorXd::Zero(7), options);
    ASSERT_TRUE(s.ok()) << t << ": " << s.status().message();
    EXPECT_LE((chain.ForwardKinematics(s->q).translation() - target).norm(), 1e-3) << t;
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(s->q[i], chain.joints()[i].lower_rad - 1e-9);
      EXPECT_LE(s->q[i], chain.joints()[i].upper_rad + 1e-9);
    }
  }
}

// Pose IK: the iiwa's tool pointing straight down at seeded yaws, over the
// table in front of it that instructions use (0.4 to 0.75 m out), within
// 1 mm and 0.1 degree.
TEST(IkTest, TheIiwaPointsItsToolDownAcrossTheTable) {
  const KinematicChain chain = ChainOf(LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value());
  Rng rng(5);
  IkOptions options;
  options.tolerance_m = 1e-3;
  options.tolerance_rad = 0.1 * M_PI / 180;
  Eigen::VectorXd seed(7);
  seed << 0, 0.8, 0, -1.6, 0, 0.7, 0;  // the tool down in front, its x axis back to the base
  for (int t = 0; t < 20; ++t) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = (Eigen::AngleAxisd(M_PI + rng.Uniform(-1.5, 1.5), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    Eigen::Vector3d p(rng.Uniform(0.4, 0.7), rng.Uniform(-0.3, 0.3), rng.Uniform(0.05, 0.3));
    if (p.head<2>().norm() > 0.75) p.head<2>() *= 0.75 / p.head<2>().norm();
    X.translation() = p;
    StatusOr<IkSolution> s = SolvePoseIk(chain, X, seed, options);
    ASSERT_TRUE(s.ok()) << t << ": " << s.status().message();
    const Eigen::Isometry3d got = chain.ForwardKinematics(s->q);
    EXPECT_LE((got.translation() - X.translation()).norm(), 1e-3) << t;
    EXPECT_GT(got.linear().col(2).dot(-Eigen::Vector3d::UnitZ()), std::cos(0.1 * M_PI / 180)) << t;
    EXPECT_LE(s->error_rad, options.tolerance_rad) << t;
  }
}

}  // namespace
}  // namespace els
