// Placing the held object by a spatial relation (the paper's Section 3.4):
// a goal from the where generator, a plan by iLQR over dynamics learned
// from rollouts, execution through IK and the motors, and the verdict.
//
// 3D: G_S draws the object's offset from the anchor's perceived box; a goal
// is kept when the object's footprint lies inside the workspace, clears
// every other perceived box by 0.3 scene units (2.1 cm) (and, if taller than where the palm
// comes down to, by the palm's reach too), D_S is sure (0.9) the relation holds
// there, and the tool can reach it: along the straight way there at
// carrying height, and where it lets go. "in" aims at the bowl's
// centre, within its rim. iLQR then minimises the squared distance of the
// tool and the object to their goals at carrying height (metres; the tool
// keeps its yaw) under the learned dynamics; the arm follows the plan, lowers
// the object to 0.05 units (3.5 mm) above its support, opens the fingers
// 6 mm wider than the object and lets it settle.
//
// 2D (the paper's baseline): the goal is drawn by the 2D G_S next to the
// anchor's rectangle in the robot camera's image (the reference view of
// vision/flat_space.h) and iLQR minimises image-plane distances under
// dynamics learned for the projected state; the depth that a picture does
// not show is left to whatever the plan does. Lowering and release are the
// same. Deterministic for a seed.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "control/ilqr.h"
#include "control/learned_dynamics.h"
#include "control/table_world.h"
#include "lang/base/status.h"
#include "world/box.h"
#include "world/space.h"
#include "world/where_model.h"

namespace els {

inline constexpr double kReleaseGap = 0.05;  // scene units above the support when the fingers open

/// What perception found on the table, in scene units.
struct TableView {
  Box object;               // the held object
  Box anchor;
  bool anchor_is_bowl = false;
  std::vector<Box> others;  // every other box seen
};

struct PlacementOptions {
  Space space = Space::k3d;
  uint64_t seed = 0;
  int horizon = 30;         // control steps of 0.1 s
  int goal_tries = 1000;
  double min_where = 0.9;         // D_S's probability that the relation holds at a goal
  double wrist_radius_m = 0.075;  // the palm's half diagonal: nothing taller than it comes down to may stand this close
  Eigen::Vector2d workspace_lo = kWorkspaceLo, workspace_hi = kWorkspaceHi;  // scene units
  RolloutOptions rollouts;
  std::function<bool()> interrupted;
  std::function<void(const std::string&)> progress;
  std::function<Status()> after_step;  // after every control step (--frames)
};

struct PlacementReport {
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  // the object's goal centre, scene units (2D: image plane x, y)
  int goal_samples = 0;
  int transitions = 0;
  double dynamics_residual = 0;                      // of the learned fit
  std::vector<double> costs;                         // iLQR's, per iteration
  double planned_error_m = 0;                        // the plan's predicted final distance to the goal
  double reached_error_m = 0;                        // measured, before lowering
  double plan_seconds = 0;                           // wall time of rollouts, fit and iLQR
};

struct PlacementPlan {
  PlacementReport report;              // what planning found
  IlqrResult ilqr;
  Eigen::VectorXd goal_state;
  Eigen::Vector3d object_goal = Eigen::Vector3d::Zero();  // metres, at carrying height (3D)
};

/// The goal, the learned dynamics and the iLQR plan; the world is untouched.
StatusOr<PlacementPlan> PlanPlacement(const ToolController& tool, std::string_view relation, const TableView& seen,
                                      const WhereModel& where, const PlacementOptions& options);
/// Follows the plan in closed loop, lowers, releases and lets it settle. An
/// unreachable step or Ctrl-C stops the arm where it is, still holding.
StatusOr<PlacementReport> ExecutePlacement(ToolController& tool, const PlacementPlan& plan, const TableView& seen,
                                           const PlacementOptions& options);
/// Both.
StatusOr<PlacementReport> PlaceHeldObject(ToolController& tool, std::string_view relation, const TableView& seen,
                                          const WhereModel& where, const PlacementOptions& options);

struct PlacementCheck {
  bool success = false;
  std::string verdict;  // why not, or what holds
};

/// The verdict from the simulator's state: object `object` at rest, the
/// relation to `anchor` holding by the rule the dataset uses (in the bowl,
/// or resting on the table), and no object off the table.
PlacementCheck CheckPlacement(const ArmWorld& world, int object, int anchor, std::string_view relation);

}  // namespace els
