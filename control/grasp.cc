#include "control/grasp.h"

#include <algorithm>
#include <cmath>

#include "lang/base/format.h"

namespace els {
namespace {

constexpr double kRoom = 0.01;          // m of air each side of the box as the open fingers come down
constexpr double kTipClearance = 0.004;  // m between the fingertips and the table
constexpr double kAbove = 0.03;         // m the fingertips pass over everything
constexpr double kMetal = 7800;         // kg/m^3
constexpr double kForcePerKg = 45;      // N of squeeze per kg at the density of metal
constexpr double kMinForce = 20;        // N
constexpr double kMissed = 0.003;       // m: a gap this small holds nothing
constexpr double kSlip = 0.003;         // m the gap may shrink while lifting

// The yaw of `yaw` + k * period nearest `near`.
double Nearest(double yaw, double period, double near) {
  return yaw + period * std::round((near - yaw) / period);
}

}  // namespace

double GraspForce(const Box& box, double scale_m) {
  return std::max(kMinForce, kForcePerKg * kMetal * 8 * (box.half_extents * scale_m).prod());
}

StatusOr<GraspPlan> PlanGrasp(const ArmWorld& world, const Box& box, double tool_yaw) {
  const double s = world.setup().scale_m;
  const Eigen::Vector3d h = box.half_extents * s;
  const bool across_x = h.x() <= h.y();
  const double width = 2 * std::min(h.x(), h.y());
  if (width + 2 * kRoom > world.MaxFingerGap())
    return FailedPrecondition(Format("it is %.0f mm across its narrower side; the fingers open to %.0f mm and need "
                                     "%.0f mm of air",
                                     width * 1000, world.MaxFingerGap() * 1000, 2 * kRoom * 1000));
  const bool round = std::abs(h.x() - h.y()) < 1e-6;
  GraspPlan plan;
  plan.grasp << box.center.head<2>() * s,
      std::max(box.center.z() * s, (box.center.z() - box.half_extents.z()) * s + world.FingerReach() + kTipClearance),
      Nearest(box.yaw_rad + (across_x ? 0 : M_PI / 2), round ? M_PI / 2 : M_PI, tool_yaw);
  plan.opening_m = width + 2 * kRoom;
  plan.force_n = std::min(GraspForce(box, s), world.MaxFingerForce());
  return plan;
}

StatusOr<GraspReport> Pick(ToolController& tool, const Box& box, const std::vector<Box>& others,
                           const GraspOptions& options) {
  ArmWorld& world = tool.world();
  const double s = world.setup().scale_m;
  GraspReport report;
  ELS_ASSIGN_OR_RETURN(plan, PlanGrasp(world, box, tool.command()[3]));
  report.plan = plan;
  auto step = [&]() -> Status {
    if (options.interrupted && options.interrupted()) return Interrupted();
    return options.after_step ? options.after_step() : Status::Ok();
  };
  double top = box.center.z() + box.half_extents.z();
  for (const Box& b : others) top = std::max(top, b.center.z() + b.half_extents.z());
  const double travel_z = std::max(tool.command()[2], top * s + world.FingerReach() + kAbove);
  Eigen::Vector4d pose = tool.command();
  pose[2] = travel_z;
  ELS_RETURN_IF_ERROR(tool.MoveTo(pose, 0.02, step));
  world.SetFingers(plan.opening_m);
  pose << plan.grasp.head<2>(), travel_z, plan.grasp[3];
  ELS_RETURN_IF_ERROR(tool.MoveTo(pose, 0.02, step));
  ELS_RETURN_IF_ERROR(tool.MoveTo(plan.grasp, 0.01, step));
  world.SetFingers(0, plan.force_n);
  double gap = world.FingerGap();
  for (int k = 0; k < 15; ++k) {  // until the fingers stop
    tool.Wait(1);
    ELS_RETURN_IF_ERROR(step());
    const double now = world.FingerGap();
    const bool still = std::abs(now - gap) < 0.0005;
    gap = now;
    if (still && k >= 2) break;
  }
  const double closed = world.FingerGap();
  pose = plan.grasp;
  pose[2] += options.lift_m;
  ELS_RETURN_IF_ERROR(tool.MoveTo(pose, 0.01, step));
  tool.Wait(2);
  report.gap_m = world.FingerGap();
  if (closed < kMissed) {
    report.verdict = "the fingers closed on nothing";
  } else if (report.gap_m < closed - kSlip || report.gap_m < kMissed) {
    report.verdict = "it slipped out of the fingers";
  } else {
    report.held = true;
    report.verdict = Format("held between the fingers %.0f mm apart", report.gap_m * 1000);
  }
  return report;
}

}  // namespace els
