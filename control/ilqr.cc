#include "control/ilqr.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <string>

namespace els {
namespace {

Eigen::VectorXd Clamp(const Eigen::VectorXd& u, const Eigen::VectorXd& u_max) {
  if (u_max.size() == 0) return u;
  return u.cwiseMax(-u_max).cwiseMin(u_max);
}

void Rollout(const IlqrProblem& p, std::vector<Eigen::VectorXd>& x, std::vector<Eigen::VectorXd>& u) {
  x.resize(p.horizon + 1);
  x[0] = p.x0;
  for (int t = 0; t < p.horizon; ++t) {
    u[t] = Clamp(u[t], p.u_max);
    x[t + 1] = p.dynamics(x[t], u[t], t);
  }
}

void Linearise(const IlqrProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& u, int t, Eigen::MatrixXd& A,
               Eigen::MatrixXd& B) {
  if (p.jacobians) {
    p.jacobians(x, u, t, A, B);
    return;
  }
  const double h = 1e-5;
  A.resize(x.size(), x.size());
  B.resize(x.size(), u.size());
  for (int i = 0; i < x.size(); ++i) {
    Eigen::VectorXd a = x, b = x;
    a[i] += h;
    b[i] -= h;
    A.col(i) = (p.dynamics(a, u, t) - p.dynamics(b, u, t)) / (2 * h);
  }
  for (int i = 0; i < u.size(); ++i) {
    Eigen::VectorXd a = u, b = u;
    a[i] += h;
    b[i] -= h;
    B.col(i) = (p.dynamics(x, a, t) - p.dynamics(x, b, t)) / (2 * h);
  }
}

}  // namespace

double IlqrCost(const IlqrProblem& p, const std::vector<Eigen::VectorXd>& x, const std::vector<Eigen::VectorXd>& u) {
  double cost = 0;
  for (int t = 0; t < p.horizon; ++t) {
    cost += u[t].dot(p.R * u[t]);
    const Eigen::VectorXd e = x[t + 1] - p.goal;
    cost += e.dot((t + 1 == p.horizon ? p.Q_final : p.Q) * e);
  }
  return cost;
}

StatusOr<IlqrResult> SolveIlqr(const IlqrProblem& p, std::vector<Eigen::VectorXd> u, const IlqrOptions& options) {
  const int n = static_cast<int>(p.x0.size()), m = static_cast<int>(p.R.rows());
  if (p.horizon < 1) return InvalidArgument("iLQR needs a horizon of at least one step");
  if (p.goal.size() != n || p.Q.rows() != n || p.Q.cols() != n || p.Q_final.rows() != n || p.Q_final.cols() != n ||
      p.R.cols() != m || (p.u_max.size() != 0 && p.u_max.size() != m) || !p.dynamics)
    return InvalidArgument("iLQR problem's sizes disagree (state " + std::to_string(n) + ", control " +
                           std::to_string(m) + ")");
  if (u.empty()) u.assign(p.horizon, Eigen::VectorXd::Zero(m));
  if (static_cast<int>(u.size()) != p.horizon)
    return InvalidArgument("iLQR got " + std::to_string(u.size()) + " initial controls for a horizon of " +
                           std::to_string(p.horizon));
  IlqrResult result;
  Rollout(p, result.x, u);
  result.u = u;
  double cost = IlqrCost(p, result.x, result.u);
  result.costs.push_back(cost);

  std::vector<Eigen::MatrixXd> K(p.horizon);
  std::vector<Eigen::VectorXd> k(p.horizon);
  Eigen::MatrixXd A, B;
  double mu = 1e-6;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (options.interrupted && options.interrupted()) return Interrupted();
    // Backward pass over the value function V(x) ~ x^T V_xx x / 2 + V_x^T x.
    Eigen::VectorXd V_x = 2 * p.Q_final * (result.x[p.horizon] - p.goal);
    Eigen::MatrixXd V_xx = 2 * p.Q_final;
    bool ok = true;
    for (int t = p.horizon - 1; t >= 0 && ok; --t) {
      Linearise(p, result.x[t], result.u[t], t, A, B);
      const Eigen::VectorXd Q_u = 2 * p.R * result.u[t] + B.transpose() * V_x;
      const Eigen::VectorXd Q_x = A.transpose() * V_x;
      const Eigen::MatrixXd Q_uu = 2 * p.R + B.transpose() * V_xx * B + mu * Eigen::MatrixXd::Identity(m, m);
      const Eigen::MatrixXd Q_ux = B.transpose() * V_xx * A;
      const Eigen::MatrixXd Q_xx = A.transpose() * V_xx * A;
      const Eigen::LLT<Eigen::MatrixXd> llt(Q_uu);
      if (llt.info() != Eigen::Success) {
        ok = false;
        break;
      }
      k[t] = -llt.solve(Q_u);
      K[t] = -llt.solve(Q_ux);
      V_x = Q_x + K[t].transpose() * Q_uu * k[t] + K[t].transpose() * Q_u + Q_ux.transpose() * k[t];
      V_xx = Q_xx + K[t].transpose() * Q_uu * K[t] + K[t].transpose() * Q_ux + Q_ux.transpose() * K[t];
      V_xx = (V_xx + V_xx.transpose()) / 2;
      if (t > 0) {  // the state cost of x_t, for the step before
        V_x += 2 * p.Q * (result.x[t] - p.goal);
        V_xx += 2 * p.Q;
      }
    }
    if (!ok) {
      mu = std::max(mu * 10, 1e-4);
      if (mu > 1e10) break;
      continue;
    }
    // Forward pass with a line search on the feedforward term.
    bool improved = false;
    for (double alpha = 1; alpha > 1e-4; alpha /= 2) {
      std::vector<Eigen::VectorXd> x_new(p.horizon + 1), u_new(p.horizon);
      x_new[0] = p.x0;
      for (int t = 0; t < p.horizon; ++t) {
        u_new[t] = Clamp(result.u[t] + alpha * k[t] + K[t] * (x_new[t] - result.x[t]), p.u_max);
        x_new[t + 1] = p.dynamics(x_new[t], u_new[t], t);
      }
      const double c = IlqrCost(p, x_new, u_new);
      if (c < cost) {
        const double drop = cost - c;
        result.x = std::move(x_new);
        result.u = std::move(u_new);
        result.K = K;
        cost = c;
        improved = true;
        result.costs.push_back(cost);
        ++result.iterations;
        mu = std::max(mu / 10, 1e-9);
        if (drop <= options.tolerance * std::abs(c)) return result;
        break;
      }
    }
    if (!improved) {
      mu *= 10;
      if (mu > 1e10) break;
    }
  }
  return result;
}

}  // namespace els
