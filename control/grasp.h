// Picking an object up with the fingers, from its perceived box.
//
// The grasp is planned from the box alone (scene units): the fingers close
// across its narrower side at its yaw (a round box from any side; of the
// equivalent yaws the one nearest the tool's), on its centre's height, but
// no lower than keeps the fingertips off the table. A box wider than the
// open fingers leave room for is refused before the arm moves. The arm lifts
// the tool over everything on the table, goes over the box, opens, comes
// down, closes with a force for the box's weight at the density of metal
// (the heavier material), waits for the fingers to stop, and lifts (the
// numbers are in control/README.md). Whether it holds the object is judged
// as a hand can judge it, by the fingers' gap: closed to nothing means they
// missed, and a gap that shrinks while lifting means it slipped out. Not thread-safe: it drives the
// arm.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "control/tool_control.h"
#include "lang/base/status.h"
#include "world/box.h"

namespace els {

struct GraspOptions {
  double lift_m = 0.05;  // how high to lift before the hand judges its grasp
  std::function<bool()> interrupted;
  std::function<Status()> after_step;  // after every control step (frames)
};

struct GraspPlan {
  Eigen::Vector4d grasp = Eigen::Vector4d::Zero();  // the tool's position (W, metres) and yaw at the grasp
  double opening_m = 0;  // the fingers' gap while coming down
  double force_n = 0;    // how hard they close
};

struct GraspReport {
  GraspPlan plan;
  bool held = false;
  double gap_m = 0;  // between the fingers after lifting
  std::string verdict;
};

/// How hard the fingers squeeze `box` (scene units; `scale_m` metres per unit).
double GraspForce(const Box& box, double scale_m);

/// The grasp for `box` (scene units) seen on the table, or why the fingers
/// cannot take it.
StatusOr<GraspPlan> PlanGrasp(const ArmWorld& world, const Box& box, double tool_yaw);

/// Plans and carries out the grasp of `box`; `others` are what else stands
/// on the table (for the height to move at). The report says whether the
/// hand holds it; an error is an unreachable pose, Ctrl-C, or a refused plan.
StatusOr<GraspReport> Pick(ToolController& tool, const Box& box, const std::vector<Box>& others,
                           const GraspOptions& options);

}  // namespace els
