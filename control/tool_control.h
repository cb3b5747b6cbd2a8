// ToolController: drives the simulated arm's tool, pointing down, through
// end-effector commands, and reads the state instructions plan over.
//
// A command is the tool's position in the table frame W (metres) and its
// yaw about the vertical. Apply() adds a displacement (dx, dy, dz, dyaw) to
// the command, turns it into joint targets by pose IK (NLopt, joint limits
// respected, seeded at the current joints) and runs the motors for one
// control step. The state is x = (tool x, y, z, yaw, object x, y, z) for one
// tracked object, all measured in the simulation. Not thread-safe.
#pragma once

#include <Eigen/Geometry>
#include <functional>

#include "control/ik.h"
#include "control/kinematic_chain.h"
#include "lang/base/status.h"
#include "world/arm_world.h"

namespace els {

inline constexpr int kStepsPerAction = 24;  // physics steps per control step
inline constexpr double kControlStep = kStepsPerAction * kArmStep;  // seconds (0.1)
inline constexpr int kStateSize = 7;  // actions are 4: dx, dy, dz, dyaw

class ToolController {
 public:
  /// `object`: the scene object whose position the state tracks.
  ToolController(ArmWorld& world, const KinematicChain& chain, int object);

  ArmWorld& world() { return *world_; }
  const ArmWorld& world() const { return *world_; }
  const KinematicChain& chain() const { return *chain_; }
  /// The commanded tool position and yaw.
  const Eigen::Vector4d& command() const { return command_; }
  Eigen::VectorXd State() const;

  /// command += u, then one control step. An unreachable command fails
  /// (FailedPrecondition, naming the pose) and leaves the command and the
  /// motors' targets as they were; the world goes on holding its pose.
  Status Apply(const Eigen::Vector4d& u);
  /// Straight-line moves to `pose` of at most `step_m` and 0.15 rad of yaw
  /// per control step; `after_step` (may be empty) runs after each.
  Status MoveTo(const Eigen::Vector4d& pose, double step_m, const std::function<Status()>& after_step = {});
  /// Control steps that only let the world run (holding the command).
  void Wait(int control_steps);

  /// The joint angles that put the tool at `pose` (pointing down), or why not.
  StatusOr<Eigen::VectorXd> Reach(const Eigen::Vector4d& pose) const;

 private:
  ArmWorld* world_;
  const KinematicChain* chain_;
  int object_;
  Eigen::Vector4d command_;
  Eigen::VectorXd q_command_;
};

/// The tool pointing down at `pose`: position in W (metres) and yaw.
Eigen::Isometry3d ToolDown(const Eigen::Vector4d& pose);

/// How the controller asks pose IK (1 mm, 0.01 rad, two restarts).
IkOptions ToolIkOptions();

/// The tool's yaw in W: the heading of its x axis.
double ToolYaw(const Eigen::Isometry3d& X_WT);

}  // namespace els
