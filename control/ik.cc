#include "control/ik.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <optional>
#include <string>

#include "world/random.h"

namespace els {
namespace {

struct Problem {
  const KinematicChain* chain;
  Eigen::Vector3d target;
  std::optional<Eigen::Matrix3d> rotation;  // pose IK
  double weight2 = 0;                       // w^2
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  const Eigen::Isometry3d X = p.chain->ForwardKinematics(q);
  const Eigen::Vector3d e = X.translation() - p.target;
  double value = e.squaredNorm();
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(grad, n);
    g = 2 * p.chain->PositionJacobian(q).transpose() * e;
  }
  if (p.rotation) {
    const Eigen::Matrix3d M = p.rotation->transpose() * X.linear();
    value += p.weight2 * (3 - M.trace());
    if (grad != nullptr) {
      // d R / d q_i = [w_i]x R, so d trace(R*^T R) / d q_i = trace(R*^T [w_i]x R).
      const Eigen::Matrix3Xd W = p.chain->AngularJacobian(q);
      for (unsigned i = 0; i < n; ++i) {
        const Eigen::Vector3d w = W.col(i);
        Eigen::Matrix3d skew;
        skew << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
        grad[i] -= p.weight2 * (p.rotation->transpose() * skew * X.linear()).trace();
      }
    }
  }
  return value;
}

std::string Format(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return text;
}

std::string FormatMm(double m) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f mm", m * 1000);
  return text;
}

double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::acos(std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0));
}

StatusOr<IkSolution> Solve(Problem problem, const Eigen::VectorXd& q_seed, const IkOptions& options) {
  const KinematicChain& chain = *problem.chain;
  const int n = chain.dof();
  if (q_seed.size() != n)
    return InvalidArgument("IK seed has " + std::to_string(q_seed.size()) + " joints, the chain " +
                           std::to_string(n));
  std::vector<double> lower(n), upper(n), x(n);
  for (int i = 0; i < n; ++i) {
    lower[i] = chain.joints()[i].lower_rad;
    upper[i] = chain.joints()[i].upper_rad;
    x[i] = std::clamp(q_seed[i], lower[i], upper[i]);
  }
  problem.weight2 = options.orientation_weight_m * options.orientation_weight_m;
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(Objective, &problem);
  opt.set_stopval(options.tolerance_m * options.tolerance_m * 1e-4);
  opt.set_ftol_abs(1e-16);
  opt.set_xtol_abs(1e-10);
  opt.set_maxeval(options.max_evaluations);
  IkSolution best;
  best.error_m = std::numeric_limits<double>::infinity();
  auto within = [&](const IkSolution& s) {
    return s.error_m <= options.tolerance_m && s.error_rad <= options.tolerance_rad;
  };
  Rng rng(0);
  for (int start = 0; start <= options.restarts; ++start) {
    if (start > 0)
      for (int i = 0; i < n; ++i) x[i] = rng.Uniform(lower[i], upper[i]);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      // NLopt also throws when round-off stops it; the error below decides.
    }
    IkSolution s;
    s.q = Eigen::Map<Eigen::VectorXd>(x.data(), n);
    const Eigen::Isometry3d X = chain.ForwardKinematics(s.q);
    s.error_m = (X.translation() - problem.target).norm();
    if (problem.rotation) s.error_rad = AngleBetween(X.linear(), *problem.rotation);
    const bool better = within(s) != within(best) ? within(s)
                                                  : s.error_m + options.orientation_weight_m * s.error_rad <
                                                        best.error_m + options.orientation_weight_m * best.error_rad;
    if (better) best = s;
    if (within(best)) break;
  }
  best.evaluations = problem.evaluations;
  if (!within(best)) {
    std::string message = "target " + Format(problem.target) + " is out of reach: the closest pose found is " +
                          FormatMm(best.error_m) + " away";
    if (problem.rotation) {
      char turn[64];
      std::snprintf(turn, sizeof turn, " and turned %.1f degrees", best.error_rad * 180 / 3.14159265358979);
      message += turn;
    }
    return FailedPrecondition(message);
  }
  return best;
}

}  // namespace

StatusOr<IkSolution> SolvePositionIk(const KinematicChain& chain, const Eigen::Vector3d& p_target,
                                     const Eigen::VectorXd& q_seed, const IkOptions& options) {
  return Solve(Problem{&chain, p_target, std::nullopt}, q_seed, options);
}

StatusOr<IkSolution> SolvePoseIk(const KinematicChain& chain, const Eigen::Isometry3d& X_target,
                                 const Eigen::VectorXd& q_seed, const IkOptions& options) {
  return Solve(Problem{&chain, X_target.translation(), Eigen::Matrix3d(X_target.linear())}, q_seed, options);
}

}  // namespace els
