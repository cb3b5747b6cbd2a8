#include "control/learned_dynamics.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

#include "world/random.h"

namespace els {

StatusOr<LinearDynamics> LinearDynamics::Fit(std::span<const Transition> data, double ridge) {
  if (data.empty()) return InvalidArgument("no transitions to learn the dynamics from");
  const int n = static_cast<int>(data[0].x.size()), m = static_cast<int>(data[0].u.size()), f = n + m + 1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(f, f), H = Eigen::MatrixXd::Zero(f, n);
  Eigen::VectorXd z(f);
  for (const Transition& t : data) {
    if (t.x.size() != n || t.u.size() != m || t.next.size() != n)
      return InvalidArgument("transitions of different sizes");
    z << t.x, t.u, 1;
    G.selfadjointView<Eigen::Lower>().rankUpdate(z);
    H += z * (t.next - t.x).transpose();
  }
  G = G.selfadjointView<Eigen::Lower>();
  G.diagonal().array() += ridge * static_cast<double>(data.size());
  const Eigen::MatrixXd W = G.ldlt().solve(H);  // f x n
  LinearDynamics model;
  model.A_ = Eigen::MatrixXd::Identity(n, n) + W.topRows(n).transpose();
  model.B_ = W.middleRows(n, m).transpose();
  model.c_ = W.row(n + m).transpose();
  double squared = 0;
  for (const Transition& t : data) squared += (model.Predict(t.x, t.u) - t.next).squaredNorm();
  model.residual_ = std::sqrt(squared / static_cast<double>(data.size()));
  return model;
}

Eigen::VectorXd LinearDynamics::Predict(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return A_ * x + B_ * u + c_;
}

StatusOr<std::vector<Transition>> CollectRollouts(const ArmWorld& world, const KinematicChain& chain, int object,
                                                  const RolloutOptions& options) {
  std::vector<Transition> data;
  Rng rng(options.seed);
  for (int r = 0; r < options.rollouts; ++r) {
    ELS_ASSIGN_OR_RETURN(copy, world.Copy());
    ToolController tool(*copy, chain, object);
    for (int t = 0; t < options.steps; ++t) {
      if (options.interrupted && options.interrupted()) return Interrupted();
      Eigen::Vector4d u;
      for (int i = 0; i < 4; ++i) u[i] = rng.Uniform(-options.u_max[i], options.u_max[i]);
      u[2] = std::abs(u[2]) * (t % 2 ? 1 : -0.5);  // explore height, mostly upwards, clear of the table
      Transition step;
      step.x = tool.State();
      step.u = u;
      if (!tool.Apply(u).ok()) break;  // out of reach: this rollout ends
      step.next = tool.State();
      data.push_back(std::move(step));
    }
  }
  if (data.empty()) return FailedPrecondition("every rollout left the arm's reach at once");
  return data;
}

}  // namespace els
