#include "control/ik.h"

#include <nlopt.hpp>

#include <cstdio>
#include <string>

#include "world/random.h"

namespace els {
namespace {

struct Problem {
  const KinematicChain* chain;
  Eigen::Vector3d target;
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  Problem& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  const Eigen::Map<const Eigen::VectorXd> q(x, n);
  const Eigen::Vector3d e = p.chain->ForwardKinematics(q).translation() - p.target;
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd> g(grad, n);
    g = 2 * p.chain->PositionJacobian(q).transpose() * e;
  }
  return e.squaredNorm();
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
  Problem problem{&chain, p_target};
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
    const Eigen::VectorXd q = Eigen::Map<Eigen::VectorXd>(x.data(), n);
    const double error = (chain.ForwardKinematics(q).translation() - p_target).norm();
    if (error < best.error_m) {
      best.q = q;
      best.error_m = error;
    }
    if (best.error_m <= options.tolerance_m) break;
  }
  best.evaluations = problem.evaluations;
  if (best.error_m > options.tolerance_m) {
    return FailedPrecondition("target " + Format(p_target) + " is out of reach: the closest pose found is " +
                              FormatMm(best.error_m) + " away");
  }
  return best;
}

}  // namespace els
