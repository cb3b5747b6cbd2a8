// iLQR: the iterative linear-quadratic regulator, for a horizon of T steps.
//
// Minimises  sum_{t=1..T} (x_t - g)^T Q (x_t - g)  +  sum_{t=0..T-1} u_t^T R u_t
// (the last state weighed by Q_final instead of Q) subject to
// x_{t+1} = f(x_t, u_t, t). Each iteration linearises f along the current
// trajectory (with the given Jacobians, or central differences), runs the
// Riccati backward pass with Levenberg-Marquardt damping mu on Q_uu, and
// rolls the new controls forward with a backtracking line search; a step is
// kept only if it lowers the cost, so the cost never rises from one
// iteration to the next. Controls are clamped to |u_i| <= u_max_i.
// Eigen only; deterministic; thread-safe.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "lang/base/status.h"

namespace els {

struct IlqrProblem {
  Eigen::VectorXd x0, goal;
  int horizon = 20;
  Eigen::MatrixXd Q, Q_final, R;
  Eigen::VectorXd u_max;  // empty: unbounded
  std::function<Eigen::VectorXd(const Eigen::VectorXd& x, const Eigen::VectorXd& u, int t)> dynamics;
  // A = df/dx, B = df/du at (x, u, t); empty: central differences.
  std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& u, int t, Eigen::MatrixXd& A,
                     Eigen::MatrixXd& B)>
      jacobians;
};

struct IlqrOptions {
  int max_iterations = 50;
  double tolerance = 1e-6;  // stop when an iteration lowers the cost by less than this fraction
  std::function<bool()> interrupted;
};

struct IlqrResult {
  std::vector<Eigen::VectorXd> x;  // x_0 .. x_T
  std::vector<Eigen::VectorXd> u;  // u_0 .. u_{T-1}
  std::vector<Eigen::MatrixXd> K;  // feedback gains: u_t + K_t (x - x_t) near the plan
  std::vector<double> costs;       // the cost of the initial controls, then after each iteration
  int iterations = 0;
};

/// Plans from `u_init` (T controls; empty: zeros of R's size).
StatusOr<IlqrResult> SolveIlqr(const IlqrProblem& problem, std::vector<Eigen::VectorXd> u_init = {},
                               const IlqrOptions& options = {});

/// The problem's cost of a trajectory.
double IlqrCost(const IlqrProblem& problem, const std::vector<Eigen::VectorXd>& x,
                const std::vector<Eigen::VectorXd>& u);

}  // namespace els
