#include "control/learned_dynamics.h"

#include <gtest/gtest.h>

#include <random>

#include "control/table_world.h"

namespace els {
namespace {

// Transitions of a known linear system are fitted back exactly.
TEST(LearnedDynamicsTest, AKnownLinearSystemIsFittedBack) {
  Eigen::MatrixXd A(3, 3), B(3, 2);
  A << 0.1, 0, 0.02, 0, -0.05, 0, 0.01, 0, 0;
  B << 1, 0, 0, 1, 0.5, 0.5;
  const Eigen::Vector3d c(0.01, -0.02, 0.0);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Transition> data;
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd x(3), u(2);
    for (int j = 0; j < 3; ++j) x[j] = uniform(rng);
    for (int j = 0; j < 2; ++j) u[j] = uniform(rng);
    data.push_back({x, u, x + A * x + B * u + c});
  }
  StatusOr<LinearDynamics> fit = LinearDynamics::Fit(data, 1e-12);  // next to no ridge: exact data
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_LT(fit->residual(), 1e-8);
  EXPECT_TRUE(fit->A().isApprox(Eigen::MatrixXd::Identity(3, 3) + A, 1e-5));
  EXPECT_TRUE(fit->B().isApprox(B, 1e-5));
  const Eigen::VectorXd x = Eigen::Vector3d(0.3, -0.2, 0.1), u = Eigen::Vector2d(0.5, -0.5);
  EXPECT_TRUE(fit->Predict(x, u).isApprox(x + A * x + B * u + c, 1e-5));
}

TEST(LearnedDynamicsTest, NoDataIsAnError) { EXPECT_FALSE(LinearDynamics::Fit({}).ok()); }

// Rollouts leave the world untouched, are seeded, and the held cube moves
// with the tool, so one linear fit explains them.
TEST(LearnedDynamicsTest, RolloutsOfTheTableAreSeededAndLinear) {
  const Robot robot = LoadUrdf(std::string(ELS_SOURCE_DIR) + "/world/robots/iiwa7.urdf").value();
  const KinematicChain chain = ChainOf(robot);
  auto world = MakeTableWorld(robot, chain, {1, 0}).value();
  world->Step(24);
  const Eigen::VectorXd q = world->JointPositions();
  RolloutOptions options;
  options.rollouts = 2;
  options.steps = 6;
  StatusOr<std::vector<Transition>> a = CollectRollouts(*world, chain, 0, options);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a->size(), 12u);
  EXPECT_TRUE(world->JointPositions().isApprox(q));
  StatusOr<std::vector<Transition>> b = CollectRollouts(*world, chain, 0, options);
  ASSERT_TRUE(b.ok());
  for (size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i].next, (*b)[i].next) << "transition " << i;
  StatusOr<LinearDynamics> fit = LinearDynamics::Fit(*a);
  ASSERT_TRUE(fit.ok());
  EXPECT_LT(fit->residual(), 0.005);
}

}  // namespace
}  // namespace els
