// LinearDynamics: a model of how the state moves under an action, learned
// from rollouts in the simulator rather than read from it.
//
// x_{t+1} = x_t + A x_t + B u_t + c, fitted by ridge regression to the
// transitions of rollouts: copies of the world in its current state, driven
// by seeded random tool displacements. One model for the whole horizon (a
// global linear fit; the paper fits time-varying ones): under the tool's IK
// and motors the held object moves with the tool, so one fit already
// explains the data (the fit's residual is reported).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "control/tool_control.h"
#include "lang/base/status.h"

namespace els {

struct Transition {
  Eigen::VectorXd x, u, next;
};

class LinearDynamics {
 public:
  static StatusOr<LinearDynamics> Fit(std::span<const Transition> data, double ridge = 1e-6);

  Eigen::VectorXd Predict(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  /// d x_{t+1} / d x_t and d x_{t+1} / d u_t.
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  /// Root-mean-square error of the fitted transitions.
  double residual() const { return residual_; }

 private:
  Eigen::MatrixXd A_, B_;  // A_ includes the identity
  Eigen::VectorXd c_;
  double residual_ = 0;
};

struct RolloutOptions {
  int rollouts = 6;
  int steps = 12;                    // control steps per rollout
  Eigen::Vector4d u_max{0.02, 0.02, 0.015, 0.15};  // per step: m, m, m, rad
  uint64_t seed = 0;
  std::function<bool()> interrupted;
};

/// Transitions of random rollouts from the world's current state (each in a
/// copy; `world` is untouched), with the state tracking `object`.
StatusOr<std::vector<Transition>> CollectRollouts(const ArmWorld& world, const KinematicChain& chain, int object,
                                                  const RolloutOptions& options);

}  // namespace els
