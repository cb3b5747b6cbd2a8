#include "control/placement.h"

#include <chrono>
#include <cmath>

#include "control/ilqr.h"
#include "lang/base/format.h"
#include "lang/lexicon.h"
#include "vision/flat_space.h"
#include "world/attributes.h"
#include "world/intersection.h"
#include "world/random.h"
#include "world/relations.h"

namespace els {
namespace {

constexpr double kClearance = 0.3;    // scene units between a goal (or the wrist) and what else is on the table
constexpr double kCarryGap = 0.3;     // scene units of air under the carried object
constexpr double kReleaseOpening = 0.006;  // m the fingers open beyond the object to let go

// The height of the surface under `xy` (scene units): a bowl's floor within
// its rim, another box's top, else the table.
double SupportHeight(const Eigen::Vector2d& xy, const TableView& seen) {
  double top = 0;
  auto consider = [&](const Box& b, bool bowl) {
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-b.yaw_rad) * (xy - b.center.head<2>());
    if (bowl) {
      if (d.norm() < b.half_extents.x() * (1 - kBowlWall))
        top = std::max(top, b.center.z() - b.half_extents.z() + kBowlWall * b.half_extents.x());
    } else if (std::abs(d.x()) < b.half_extents.x() && std::abs(d.y()) < b.half_extents.y()) {
      top = std::max(top, b.center.z() + b.half_extents.z());
    }
  };
  consider(seen.anchor, seen.anchor_is_bowl);
  for (const Box& b : seen.others) consider(b, false);
  return top;
}

bool InsideWorkspace(const Box& box, const PlacementOptions& options) {
  for (const Eigen::Vector3d& c : box.Corners())
    if ((c.head<2>().array() < options.workspace_lo.array()).any() ||
        (c.head<2>().array() > options.workspace_hi.array()).any())
      return false;
  return true;
}

// A 3D goal for the object's centre (scene units), resting where it is to go.
StatusOr<Eigen::Vector3d> SampleGoal(const ToolController& tool, std::string_view relation, const TableView& seen,
                                     const WhereModel& where, const PlacementOptions& options,
                                     const Eigen::Vector4d& grip, double carry_z, Rng& rng, int& samples) {
  const Box& anchor = seen.anchor;
  const Eigen::Vector3d& h = seen.object.half_extents;
  const double s = tool.world().setup().scale_m;
  const bool in = relation == "in", on = relation == "on";
  double room = 0;
  if (in) {
    if (!seen.anchor_is_bowl) return FailedPrecondition("only a bowl can have something put in it");
    room = anchor.half_extents.x() * (1 - kBowlWall) - h.head<2>().norm() - 0.05;
    if (room < 0) return FailedPrecondition("the object is too large for the bowl's rim");
  }
  if (on && seen.anchor_is_bowl) return FailedPrecondition("a bowl takes things in it, not on it");
  if (on) room = anchor.half_extents.head<2>().minCoeff() / 2;  // its centre over the top's middle
  const Eigen::Vector3d start = tool.State().tail<3>();  // the object now, metres
  for (samples = 1; samples <= options.goal_tries; ++samples) {
    Box goal = seen.object;
    if (in || on) {
      const double r = room * std::sqrt(rng.Uniform()), a = rng.Uniform(0, 2 * M_PI);
      const double support = in ? anchor.center.z() - anchor.half_extents.z() + kBowlWall * anchor.half_extents.x()
                                : anchor.center.z() + anchor.half_extents.z();
      goal.center << anchor.center.x() + r * std::cos(a), anchor.center.y() + r * std::sin(a), support + h.z();
    } else {
      ELS_ASSIGN_OR_RETURN(offset, where.SampleOffset(relation, rng));
      goal.center << anchor.center.head<2>() + offset.head<2>(), h.z();
    }
    if (!InsideWorkspace(goal, options)) continue;
    // Room around the object, and around the wrist for what is taller than
    // the wrist comes down to.
    Box padded = goal, wrist = goal;
    padded.half_extents += Eigen::Vector3d::Constant(kClearance);
    const double radius = options.wrist_radius_m / s + kClearance;
    wrist.half_extents.head<2>() = wrist.half_extents.head<2>().cwiseMax(Eigen::Vector2d(radius, radius));
    const double wrist_bottom = goal.center.z() + kReleaseGap + (grip[2] + tool.world().PalmGap()) / s;
    auto clear_of = [&](const Box& b) {
      return !Interpenetrate(padded, b) && (b.center.z() + b.half_extents.z() <= wrist_bottom || !Interpenetrate(wrist, b));
    };
    bool clear = in || on || clear_of(anchor);
    for (const Box& b : seen.others) clear = clear && clear_of(b);
    if (!clear) continue;
    if (!in && !on) {
      ELS_ASSIGN_OR_RETURN(p, where.Probability(relation, goal, anchor));
      if (p < options.min_where) continue;
    }
    // Reachable on the way there at carrying height (the plan keeps close to
    // the straight line).
    const Eigen::Vector3d carry(goal.center.x() * s, goal.center.y() * s, carry_z);
    const Eigen::Vector3d release = goal.center * s + Eigen::Vector3d(0, 0, kReleaseGap * s);
    bool reachable = true;
    for (int k = 1; k <= 5 && reachable; ++k) {
      Eigen::Vector4d pose;
      pose << start + (carry - start) * k / 5.0 + grip.head<3>(), grip[3];
      reachable = tool.Reach(pose).ok();
    }
    // Where it lets go, and 1 cm around it (the closed loop may overshoot).
    for (int k = 0; k < 5 && reachable; ++k) {
      Eigen::Vector4d pose;
      pose << release + grip.head<3>(), grip[3];
      if (k > 0) pose[(k - 1) / 2] += (k % 2 ? 0.01 : -0.01);
      reachable = tool.Reach(pose).ok();
    }
    if (!reachable) continue;
    return goal.center;
  }
  return FailedPrecondition("no goal for \"" + std::string(relation) + "\" that G_S drew in " +
                            std::to_string(options.goal_tries) +
                            " tries lies on the table, clear of the other objects and within the arm's reach");
}

// The 2D baseline's goal: the object's place in the reference image.
StatusOr<Eigen::Vector2d> SampleFlatGoal(std::string_view relation, const TableView& seen, const WhereModel& where,
                                         const PlacementOptions& options, Rng& rng, int& samples) {
  const Box anchor = FlatBox(seen.anchor);
  Box ground;  // the workspace on the table, as the image shows it
  ground.center << (options.workspace_lo + options.workspace_hi) / 2, 0;
  ground.half_extents << (options.workspace_hi - options.workspace_lo) / 2, 0;
  const Box bounds = FlatBox(ground);
  for (samples = 1; samples <= options.goal_tries; ++samples) {
    Box goal = FlatBox(seen.object);
    if (relation == "in" || relation == "on") {
      goal.center.head<2>() = anchor.center.head<2>();  // 2D D_S knows neither: the anchor's centre
      return Eigen::Vector2d(goal.center.head<2>());
    }
    ELS_ASSIGN_OR_RETURN(offset, where.SampleOffset(relation, rng));
    goal.center.head<2>() = anchor.center.head<2>() + offset.head<2>();
    if (std::abs(goal.center.x() - bounds.center.x()) > bounds.half_extents.x() ||
        std::abs(goal.center.y() - bounds.center.y()) > bounds.half_extents.y())
      continue;
    ELS_ASSIGN_OR_RETURN(p, where.Probability(relation, goal, anchor));
    if (p >= options.min_where) return Eigen::Vector2d(goal.center.head<2>());
  }
  return FailedPrecondition("no image goal for \"" + std::string(relation) + "\" that the 2D G_S drew in " +
                            std::to_string(options.goal_tries) + " tries lies in the table's image");
}

Eigen::VectorXd Flatten(const Eigen::VectorXd& x, double s) {
  Eigen::VectorXd f(4);
  f << FlatPoint(x.head<3>() / s), FlatPoint(x.tail<3>() / s);
  return f;
}

}  // namespace

StatusOr<PlacementPlan> PlanPlacement(const ToolController& tool, std::string_view relation, const TableView& seen,
                                      const WhereModel& where, const PlacementOptions& options) {
  const bool flat = options.space == Space::k2d;  // the image plane of the reference view
  if (!where.Knows(relation) && relation != "in" && relation != "on")
    return FailedPrecondition("the where model has not learned \"" + std::string(relation) + "\"");
  const auto started = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  const ArmWorld& world = tool.world();
  const double s = world.setup().scale_m;
  PlacementPlan result;
  PlacementReport& report = result.report;
  const Eigen::VectorXd x0 = tool.State();
  Eigen::Vector4d grip;  // the tool from the object, and its yaw
  grip << x0.head<3>() - x0.tail<3>(), x0[3];
  double highest = seen.anchor.center.z() + seen.anchor.half_extents.z();
  for (const Box& b : seen.others) highest = std::max(highest, b.center.z() + b.half_extents.z());
  const double carry_z = std::max(x0[6], (highest + kCarryGap + seen.object.half_extents.z()) * s);

  // Dynamics learned from rollouts in copies of the world.
  RolloutOptions rollout_options = options.rollouts;
  rollout_options.seed = options.seed + 1;
  rollout_options.interrupted = options.interrupted;
  ELS_ASSIGN_OR_RETURN(data, CollectRollouts(world, tool.chain(), world.held(), rollout_options));
  if (flat)
    for (Transition& t : data) {
      t.x = Flatten(t.x, s);
      t.next = Flatten(t.next, s);
    }
  ELS_ASSIGN_OR_RETURN(model, LinearDynamics::Fit(data));
  report.transitions = static_cast<int>(data.size());
  report.dynamics_residual = model.residual();
  say(Format("dynamics learned from %d transitions of %d rollouts (residual %.4f)", report.transitions,
             options.rollouts.rollouts, report.dynamics_residual));

  // iLQR on the learned model: costs in metres (3D) or image-plane units (2D).
  IlqrProblem problem;
  problem.x0 = flat ? Flatten(x0, s) : x0;
  problem.horizon = options.horizon;
  Eigen::VectorXd q(flat ? 4 : kStateSize);
  if (flat) {
    q.setConstant(1e2);  // one unit of the image plane weighs as 10 cm
  } else {
    q << 1e4, 1e4, 1e4, 1, 1e4, 1e4, 1e4;
  }
  problem.Q = q.asDiagonal();
  problem.Q_final = 10 * problem.Q;
  problem.R = Eigen::Vector4d(1e3, 1e3, 1e3, 10).asDiagonal();
  problem.u_max = options.rollouts.u_max;
  problem.dynamics = [&model](const Eigen::VectorXd& x, const Eigen::VectorXd& u, int) { return model.Predict(x, u); };
  problem.jacobians = [&model](const Eigen::VectorXd&, const Eigen::VectorXd&, int, Eigen::MatrixXd& A,
                               Eigen::MatrixXd& B) {
    A = model.A();
    B = model.B();
  };
  IlqrOptions ilqr_options;
  ilqr_options.interrupted = options.interrupted;

  // A goal, and a plan to it whose every tool pose the arm can reach (3D;
  // the 2D baseline cannot know). Up to kPlans goals are tried.
  Rng rng(options.seed);
  Eigen::VectorXd& goal_state = result.goal_state;
  Eigen::Vector3d& object_goal = result.object_goal;
  constexpr int kPlans = 10;
  for (int attempt = 1;; ++attempt) {
    int draws = 0;
    if (flat) {
      ELS_ASSIGN_OR_RETURN(goal, SampleFlatGoal(relation, seen, where, options, rng, draws));
      report.goal << goal, 0;
      goal_state = Eigen::VectorXd(4);
      const Eigen::VectorXd f0 = Flatten(x0, s);
      goal_state << goal + (f0.head<2>() - f0.tail<2>()), goal;
    } else {
      ELS_ASSIGN_OR_RETURN(goal, SampleGoal(tool, relation, seen, where, options, grip, carry_z, rng, draws));
      report.goal = goal;
      object_goal << goal.head<2>() * s, carry_z;
      goal_state = Eigen::VectorXd(kStateSize);
      goal_state << object_goal + grip.head<3>(), grip[3], object_goal;
    }
    report.goal_samples += draws;
    problem.goal = goal_state;
    ELS_ASSIGN_OR_RETURN(solved, SolveIlqr(problem, {}, ilqr_options));
    bool reachable = true;
    for (size_t t = 1; t < solved.x.size() && reachable && !flat; ++t)
      reachable = tool.Reach(solved.x[t].head<4>()).ok();
    result.ilqr = std::move(solved);
    if (reachable) break;
    if (attempt == kPlans)
      return FailedPrecondition(Format("none of %d plans to goals G_S drew for \"%s\" stays within the arm's reach",
                                       kPlans, std::string(relation).c_str()));
  }
  const Eigen::Vector3d& g = report.goal;
  const char* from = relation == "in" || relation == "on" ? "over the anchor" : "from G_S";  // no G_S for those
  if (flat) {
    say(Format("2D goal %s in the image: (%.2f, %.2f) (%d draws)", from, g.x(), g.y(), report.goal_samples));
  } else {
    say(Format("goal %s: (%.2f, %.2f, %.2f) in scene units (%d draws)", from, g.x(), g.y(), g.z(),
               report.goal_samples));
  }
  const IlqrResult& plan = result.ilqr;
  report.costs = plan.costs;
  const Eigen::VectorXd& predicted = plan.x.back();
  report.planned_error_m = flat ? (predicted.tail<2>() - goal_state.tail<2>()).norm() * s
                                        : (predicted.tail<3>() - goal_state.tail<3>()).norm();
  report.plan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  say(Format("iLQR: cost %.1f -> %.3f in %d iterations; planned %.1f mm from the goal", plan.costs.front(),
             plan.costs.back(), plan.iterations, report.planned_error_m * 1000));
  return result;
}

StatusOr<PlacementReport> ExecutePlacement(ToolController& tool, const PlacementPlan& planned, const TableView& seen,
                                           const PlacementOptions& options) {
  const bool flat = options.space == Space::k2d;
  ArmWorld& world = tool.world();
  const double s = world.setup().scale_m;
  PlacementReport report = planned.report;
  const IlqrResult& plan = planned.ilqr;
  const Eigen::VectorXd& goal_state = planned.goal_state;
  const Eigen::Vector4d u_max = options.rollouts.u_max;
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  // Execute, lower onto the support, release, settle, lift the tool away.
  // Closed loop: the plan's feedback gains correct what the model missed.
  for (int t = 0; t < static_cast<int>(plan.u.size()); ++t) {
    if (options.interrupted && options.interrupted()) return Interrupted();
    const Eigen::VectorXd x = flat ? Flatten(tool.State(), s) : tool.State();
    Eigen::Vector4d u = plan.u[t];
    if (!plan.K.empty()) u += plan.K[t] * (x - plan.x[t]);
    u = u.cwiseMax(-u_max).cwiseMin(u_max);
    ELS_RETURN_IF_ERROR(tool.Apply(u));
    if (options.after_step) ELS_RETURN_IF_ERROR(options.after_step());
  }
  const Eigen::VectorXd reached = tool.State();
  report.reached_error_m = flat ? (Flatten(reached, s).tail<2>() - goal_state.tail<2>()).norm() * s
                                        : (reached.tail<3>() - planned.object_goal).norm();
  say(Format("carried to %.1f mm from the goal", report.reached_error_m * 1000));
  const Eigen::Vector2d over = reached.segment<2>(4) / s;
  const double release_z = (SupportHeight(over, seen) + seen.object.half_extents.z() + kReleaseGap) * s;
  Eigen::Vector4d down = tool.command();
  down[2] += release_z - reached[6];
  auto stepped = [&](Status status) -> Status {
    ELS_RETURN_IF_ERROR(status);
    return options.after_step ? options.after_step() : Status::Ok();
  };
  const int lowering = std::max(1, static_cast<int>(std::ceil((tool.command()[2] - down[2]) / 0.01)));
  const Eigen::Vector4d step = (down - tool.command()) / lowering;
  for (int k = 0; k < lowering; ++k) {
    if (options.interrupted && options.interrupted()) return Interrupted();
    ELS_RETURN_IF_ERROR(stepped(tool.Apply(step)));
  }
  const Eigen::Vector3d& h = seen.object.half_extents;
  world.SetFingers(2 * std::min(h.x(), h.y()) * s + kReleaseOpening);
  for (int k = 0; k < 10; ++k) ELS_RETURN_IF_ERROR(stepped((tool.Wait(1), Status::Ok())));
  Eigen::Vector4d lift = Eigen::Vector4d::Zero();
  lift[2] = 0.01;
  for (int k = 0; k < 5; ++k) ELS_RETURN_IF_ERROR(stepped(tool.Apply(lift)));
  // Settle: until nothing moves, for at most 3 s.
  for (int k = 0; k < 30 && (k < 5 || world.MaxObjectSpeed() > 0.005); ++k)
    ELS_RETURN_IF_ERROR(stepped((tool.Wait(1), Status::Ok())));
  return report;
}

StatusOr<PlacementReport> PlaceHeldObject(ToolController& tool, std::string_view relation, const TableView& seen,
                                          const WhereModel& where, const PlacementOptions& options) {
  ELS_ASSIGN_OR_RETURN(plan, PlanPlacement(tool, relation, seen, where, options));
  return ExecutePlacement(tool, plan, seen, options);
}

PlacementCheck CheckPlacement(const ArmWorld& world, int object, int anchor, std::string_view relation) {
  const Scene scene = world.CurrentScene();
  const ArmSetup& setup = world.setup();
  PlacementCheck check;
  for (size_t i = 0; i < scene.size(); ++i) {
    const Eigen::Vector3d& c = scene.object(i).box.center;
    if ((c.head<2>().array() < setup.table_lo.array()).any() || (c.head<2>().array() > setup.table_hi.array()).any() ||
        c.z() < -0.5) {
      check.verdict = "the " + scene.object(i).Description() + " fell off the table";
      return check;
    }
  }
  if (world.MaxObjectSpeed() > 0.01) {
    check.verdict = "the objects are still moving";
    return check;
  }
  const Object& o = scene.object(object);
  const Object& a = scene.object(anchor);
  const std::string what = "the " + o.Description(),
                    where_to = std::string(RelationPhrase(relation)) + " the " + a.Description();
  const bool supported = relation == "in" || relation == "on";  // by the anchor, not the table
  if (!supported && std::abs(o.box.center.z() - o.box.half_extents.z()) > 0.15) {
    check.verdict = what + " does not rest on the table";
    return check;
  }
  if (!Holds(relation, o, a)) {
    check.verdict = what + " is not " + where_to;
    return check;
  }
  check.success = true;
  check.verdict = what + " is " + where_to + (supported ? "" : ", on the table");
  return check;
}

}  // namespace els
