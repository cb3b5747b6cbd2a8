#include "control/ik.h"

#include <nlopt.hpp>

#include <cstdio>
#include <string>

namespace els {
namespace {

struct Problem {
  const KinematicChain* chain;
  Eigen::Vector3d target;
  Eigen::VectorXd seed;
  double seed_weight;
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  const Eigen::Vector3d e = p.chain->ForwardKinematics(q).translation() - p.target;
  const Eigen::VectorXd dq = q - p.seed;
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(grad, n);
    g = 2 * p.chain->PositionJacobian(q).transpose() * e + 2 * p.seed_weight * dq;
  }
  return e.squaredNorm() + p.seed_weight * dq.squaredNorm();
}

std::string Format(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return text;
}

}  // namespace

StatusOr<IkSolution> SolvePositionIk(const KinematicChain& chain, const Eigen::Vector3d& p_target,
                                     const Eigen::VectorXd& q_seed, const IkOptions& options) {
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
  Problem problem{&chain, p_target, Eigen::Map<Eigen::VectorXd>(x.data(), n), options.seed_weight};
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(Objective, &problem);
  opt.set_ftol_abs(1e-14);
  opt.set_xtol_abs(1e-10);
  opt.set_maxeval(options.max_evaluations);
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception& e) {
    // NLopt throws on a roundoff-limited stop too; the error check below decides.
  }
  IkSolution solution;
  solution.q = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  solution.error_m = (chain.ForwardKinematics(solution.q).translation() - p_target).norm();
  solution.evaluations = problem.evaluations;
  if (solution.error_m > options.tolerance_m) {
    return FailedPrecondition("target " + Format(p_target) + " is out of reach: the closest pose found is " +
                              std::to_string(solution.error_m * 1000).substr(0, 8) + " mm away");
  }
  return solution;
}

}  // namespace els
