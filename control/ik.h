// Inverse kinematics for a tool position or pose, solved with NLopt (SLSQP).
//
// Minimises |p_BT(q) - p_target|^2 within the joint limits (for a pose, plus
// w^2 (3 - trace(R_target^T R_BT(q))), about w^2 theta^2 for a small angle
// theta off the target's orientation), starting from
// q_seed: a local method, so a redundant arm ends near the seed's posture.
// When that start falls into a local minimum, it starts again from seeded
// random postures (deterministic). Thread-safe (no shared state).
#pragma once

#include <Eigen/Core>

#include "control/kinematic_chain.h"
#include "lang/base/status.h"

namespace els {

struct IkOptions {
  double tolerance_m = 1e-4;    // success: position error at most this
  double tolerance_rad = 1e-3;  // and, for a pose, orientation error at most this
  double orientation_weight_m = 0.1;  // w: metres that weigh as much as one radian
  int max_evaluations = 2000;   // per start
  int restarts = 8;             // further starts if the seed's fails
};

struct IkSolution {
  Eigen::VectorXd q;
  double error_m = 0;   // |p_BT(q) - p_target|
  double error_rad = 0;  // angle between R_BT(q) and the target's (pose IK)
  int evaluations = 0;
};

/// The joint angles, or FailedPrecondition naming the target and the closest
/// approach when the target is out of reach.
StatusOr<IkSolution> SolvePositionIk(const KinematicChain& chain, const Eigen::Vector3d& p_target,
                                     const Eigen::VectorXd& q_seed, const IkOptions& options = {});

/// The same for a whole tool pose X_target (position and orientation).
StatusOr<IkSolution> SolvePoseIk(const KinematicChain& chain, const Eigen::Isometry3d& X_target,
                                 const Eigen::VectorXd& q_seed, const IkOptions& options = {});

}  // namespace els
