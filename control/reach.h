// The table area the arm reaches with its tool pointing down: a grid of
// points over the table at one tool height, each tried by pose IK (as the
// tool controller does, control/tool_control.h) at yaw 0 and 90 degrees;
// a point counts when either yaw is reachable. Deterministic.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "control/kinematic_chain.h"
#include "lang/base/status.h"
#include "world/arm_world.h"

namespace els {

struct ReachMap {
  Eigen::Vector2d lo, hi;   // the grid's corners, scene units
  double step = 0;          // scene units between points
  int nx = 0, ny = 0;
  std::vector<char> reached;  // nx * ny, row y, column x: 1 reached
  double scale_m = 0.1;     // metres per scene unit

  bool At(int ix, int iy) const { return reached[static_cast<size_t>(iy * nx + ix)] != 0; }
  /// The reached points' area, m^2 (each point stands for step x step).
  double AreaM2() const;
  /// The share of the points within [lo, hi] (scene units) that are reached.
  double Covered(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;
};

/// Over the setup's table at tool height `z` (scene units above the table
/// top), `step` apart; `q_seed` is the IK's first start. `interrupted` (may
/// be empty) is polled once a row: Interrupted when it says so.
StatusOr<ReachMap> MeasureReach(const KinematicChain& chain, const ArmSetup& setup, double z, double step,
                                const Eigen::VectorXd& q_seed, const std::function<bool()>& interrupted = {});

}  // namespace els
