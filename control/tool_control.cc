#include "control/tool_control.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/ik.h"

namespace els {

double ToolYaw(const Eigen::Isometry3d& X_WT) { return std::atan2(X_WT.linear()(1, 0), X_WT.linear()(0, 0)); }

ToolController::ToolController(ArmWorld& world, const KinematicChain& chain, int object)
    : world_(&world), chain_(&chain), object_(object) {
  const Eigen::Isometry3d X_WT = world.ToolPose();
  command_ << X_WT.translation(), ToolYaw(X_WT);
  q_command_ = world.JointPositions();
}

Eigen::VectorXd ToolController::State() const {
  const Eigen::Isometry3d X_WT = world_->ToolPose();
  Eigen::VectorXd x(kStateSize);
  x << X_WT.translation(), ToolYaw(X_WT), world_->ObjectPosition(object_);
  return x;
}

Eigen::Isometry3d ToolDown(const Eigen::Vector4d& pose) {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.linear() = (Eigen::AngleAxisd(pose[3], Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_WT.translation() = pose.head<3>();
  return X_WT;
}

IkOptions ToolIkOptions() {
  IkOptions options;
  options.tolerance_m = 1e-3;
  options.tolerance_rad = 0.01;
  options.restarts = 2;
  return options;
}

StatusOr<Eigen::VectorXd> ToolController::Reach(const Eigen::Vector4d& pose) const {
  StatusOr<IkSolution> s =
      SolvePoseIk(*chain_, world_->setup().X_WB.inverse() * ToolDown(pose), q_command_, ToolIkOptions());
  if (!s.ok()) {
    char where[120];
    std::snprintf(where, sizeof where, "the arm cannot put its tool at (%.3f, %.3f, %.3f) m, yaw %.0f degrees: ",
                  pose[0], pose[1], pose[2], pose[3] * 180 / M_PI);
    return Status(s.status().code(), where + s.status().message());
  }
  return s->q;
}

Status ToolController::Apply(const Eigen::Vector4d& u) {
  const Eigen::Vector4d next = command_ + u;
  ELS_ASSIGN_OR_RETURN(q, Reach(next));
  command_ = next;
  q_command_ = q;
  world_->SetJointTargets(q);
  world_->Step(kStepsPerAction);
  return Status::Ok();
}

Status ToolController::MoveTo(const Eigen::Vector4d& pose, double step_m, const std::function<Status()>& after_step) {
  const Eigen::Vector4d delta = pose - command_;
  const int steps = std::max({1, static_cast<int>(std::ceil(delta.head<3>().norm() / step_m)),
                              static_cast<int>(std::ceil(std::abs(delta[3]) / 0.15))});
  const Eigen::Vector4d u = delta / steps;
  for (int k = 0; k < steps; ++k) {
    ELS_RETURN_IF_ERROR(Apply(u));
    if (after_step) ELS_RETURN_IF_ERROR(after_step());
  }
  return Status::Ok();
}

void ToolController::Wait(int control_steps) { world_->Step(control_steps * kStepsPerAction); }

}  // namespace els
