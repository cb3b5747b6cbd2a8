#include "control/ilqr.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace els {
namespace {

// A double integrator in 2-D: position and velocity, force as control.
IlqrProblem DoubleIntegrator() {
  const double dt = 0.1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(4, 4);
  A(0, 2) = A(1, 3) = dt;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 2);
  B(2, 0) = B(3, 1) = dt;
  IlqrProblem p;
  p.x0 = Eigen::Vector4d(1, -2, 0, 0.5);
  p.goal = Eigen::Vector4d(0, 0, 0, 0);
  p.horizon = 30;
  p.Q = Eigen::MatrixXd::Identity(4, 4);
  p.Q_final = 10 * Eigen::MatrixXd::Identity(4, 4);
  p.R = 0.01 * Eigen::MatrixXd::Identity(2, 2);
  p.dynamics = [A, B](const Eigen::VectorXd& x, const Eigen::VectorXd& u, int) -> Eigen::VectorXd {
    return A * x + B * u;
  };
  return p;
}

// The optimum of a linear-quadratic problem, solved as one least-squares
// problem over all controls: x = S x0 + M U.
double BatchOptimum(const IlqrProblem& p, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const int n = 4, m = 2, T = p.horizon;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n * T, m * T);
  Eigen::VectorXd free(n * T);
  Eigen::VectorXd x = p.x0;
  for (int t = 0; t < T; ++t) {
    x = A * x;
    free.segment(n * t, n) = x;
    for (int s = 0; s <= t; ++s) {
      Eigen::MatrixXd P = B;
      for (int r = s; r < t; ++r) P = A * P;
      M.block(n * t, m * s, n, m) = P;
    }
  }
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n * T, n * T);
  for (int t = 0; t < T; ++t) W.block(n * t, n * t, n, n) = t + 1 == T ? p.Q_final : p.Q;
  const Eigen::MatrixXd Rb = Eigen::MatrixXd::Identity(m * T, m * T) * p.R(0, 0);
  const Eigen::VectorXd U = (M.transpose() * W * M + Rb).ldlt().solve(-M.transpose() * W * free);
  const Eigen::VectorXd e = free + M * U;
  return e.dot(W * e) + U.dot(Rb * U);
}

TEST(IlqrTest, OnALinearSystemTheCostFallsMonotonicallyToTheLqrOptimum) {
  IlqrProblem p = DoubleIntegrator();
  StatusOr<IlqrResult> r = SolveIlqr(p);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_GE(r->costs.size(), 2u);
  for (size_t i = 1; i < r->costs.size(); ++i) EXPECT_LE(r->costs[i], r->costs[i - 1]) << i;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(4, 4);
  A(0, 2) = A(1, 3) = 0.1;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 2);
  B(2, 0) = B(3, 1) = 0.1;
  const double optimum = BatchOptimum(p, A, B);
  EXPECT_NEAR(r->costs.back(), optimum, 1e-6 * optimum);
  EXPECT_LE(r->iterations, 3);  // exact in one step, up to round-off
  EXPECT_NEAR(IlqrCost(p, r->x, r->u), r->costs.back(), 1e-9);
}

TEST(IlqrTest, OnAPendulumTheCostNeverRises) {
  // Swing a damped pendulum (angle, rate) up to the top with a bounded torque.
  IlqrProblem p;
  p.x0 = Eigen::Vector2d(0, 0);
  p.goal = Eigen::Vector2d(M_PI, 0);
  p.horizon = 100;
  p.Q = Eigen::Vector2d(0.1, 0.01).asDiagonal();
  p.Q_final = Eigen::Vector2d(100, 10).asDiagonal();
  p.R = 0.01 * Eigen::MatrixXd::Identity(1, 1);
  p.u_max = Eigen::VectorXd::Constant(1, 6.0);
  p.dynamics = [](const Eigen::VectorXd& x, const Eigen::VectorXd& u, int) -> Eigen::VectorXd {
    const double dt = 0.05;
    const double acc = -9.81 * std::sin(x[0]) - 0.1 * x[1] + u[0];
    return Eigen::Vector2d(x[0] + dt * x[1], x[1] + dt * acc);
  };
  StatusOr<IlqrResult> r = SolveIlqr(p);
  ASSERT_TRUE(r.ok());
  for (size_t i = 1; i < r->costs.size(); ++i) EXPECT_LE(r->costs[i], r->costs[i - 1]) << i;
  EXPECT_LT(r->costs.back(), 0.05 * r->costs.front());
  EXPECT_NEAR(r->x.back()[0], M_PI, 0.1);
  for (const Eigen::VectorXd& u : r->u) EXPECT_LE(std::abs(u[0]), 6.0 + 1e-12);
}

TEST(IlqrTest, MismatchedSizesAreRefused) {
  IlqrProblem p = DoubleIntegrator();
  p.goal = Eigen::Vector3d::Zero();
  EXPECT_EQ(SolveIlqr(p).status().code(), StatusCode::kInvalidArgument);
  p = DoubleIntegrator();
  EXPECT_EQ(SolveIlqr(p, {Eigen::Vector2d::Zero()}).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace els
