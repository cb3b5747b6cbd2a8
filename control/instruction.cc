#include "control/instruction.h"

#include <chrono>
#include <optional>

#include "control/arm_props.h"
#include "control/grasp.h"
#include "control/table_perception.h"
#include "control/table_world.h"
#include "control/tool_control.h"
#include "lang/base/format.h"
#include "lang/lexicon.h"
#include "vision/grounding.h"
#include "vision/renderer.h"
#include "vision/what_model.h"
#include "world/arm_world.h"
#include "world/attributes.h"
#include "world/relations.h"
#include "world/scene.h"
#include "world/where_model.h"

namespace els {
namespace {

// The simulator's object nearest `box` (not `except`), for the verdict and
// the planner's measured state only; -1 if none is within half a unit.
int TruthOf(const ArmWorld& world, const Box& box, int except) {
  const Scene truth = world.CurrentScene();
  double nearest = 0.5;
  int found = -1;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (truth.object(i).box.center - box.center).head<2>().norm();
    if (static_cast<int>(i) != except && d < nearest) nearest = d, found = static_cast<int>(i);
  }
  return found;
}

// The instruction's object and anchor, found by perception in one RGB-D
// image of the robot's camera.
struct Grounded {
  TableView seen;
  bool picking = false;    // the object is on the table, not in the hand
  int object_truth = -1;   // the simulator's objects the boxes are (FindTruths)
  int anchor_truth = -1;
};

// "the red cube": what the tree says of object o ("it" for a pronoun).
std::string Phrase(const DependencyTree& tree, int o) {
  for (int m : tree.objects[o].mentions)
    if (!tree.mentions[m].pronoun) return "\"the " + tree.objects[o].attributes.Describe() + "\"";
  return "\"it\"";
}

int AnchorOf(const DependencyTree& tree) {
  return tree.goal >= 0 ? tree.mentions[tree.relations[tree.goal].object].object : -1;
}

// With `released`, the arm looks where it let go of that box (SeeReleased).
StatusOr<Grounded> Perceive(ArmWorld& world, Renderer& renderer, const DependencyTree& tree,
                            const InstructionModels& models, const InstructionOptions& options, FeatureMap& map,
                            InstructionReport& report, const std::optional<Box>& released = std::nullopt) {
  const int object = tree.mentions[tree.target].object, anchor = AnchorOf(tree);
  // Render the table from the robot's camera and lift it into the map.
  const Camera camera = RobotCamera();
  Frame frame;
  map.Clear();
  if (options.arm_in_view) {
    const std::vector<Prop> props = ArmProps(world);
    ELS_RETURN_IF_ERROR(renderer.Render(world.CurrentScene(), Stage{props, false}, camera, frame));
  } else {
    ELS_RETURN_IF_ERROR(renderer.Render(world.CurrentScene(), camera, frame));
  }
  ELS_RETURN_IF_ERROR(map.Fuse(frame.rgb, frame.depth, camera));
  report.camera = camera;
  report.rgb = frame.rgb;
  TableSight sight;
  if (released) {
    sight = SeeReleased(map, *released);
  } else {
    ELS_ASSIGN_OR_RETURN(seen, SeeTable(map, HandOf(world)));
    sight = std::move(seen);
  }
  const bool in_hand = sight.holding && !released;
  const int first = sight.holding ? 1 : 0;  // candidates[0] is the hand's box when there is one
  // Ground the two phrases, without the goal (it does not hold yet).
  DependencyTree refexp = tree;
  std::vector<Box> candidates;
  std::vector<Eigen::VectorXf> features;
  if (sight.holding) {
    candidates.push_back(sight.held);
    features.push_back(sight.held_features);
  }
  for (const Proposal& p : sight.proposals) {
    candidates.push_back(p.box);
    features.push_back(CropFeatures(map, p.box));
  }
  GroundingOptions grounding_options;
  if (options.camera_frame) grounding_options.view = camera;
  grounding_options.discourse = NearestCandidates(options.discourse, candidates);
  for (const Mention& m : tree.mentions)
    if (m.outside && grounding_options.discourse.empty())
      return FailedPrecondition("\"" + tree.words[m.noun].form + "\" names nothing on the table (" +
                                (options.discourse.empty() ? "nothing was named before" : "what was named is not there") +
                                ")");
  ELS_ASSIGN_OR_RETURN(grounding, Ground(refexp, candidates, features, *models.what, *models.where, grounding_options));
  auto phrase = [&](int o) { return Phrase(tree, o); };
  if (grounding.ranked.empty())
    return FailedPrecondition("nothing on the table fits " + phrase(object) +
                              (anchor >= 0 ? " and " + phrase(anchor) : std::string()) +
                              " (D_A 0.4 or more for each, in the robot camera's view)");
  // Either phrase may be the ambiguous one: ground with each as the referent.
  std::vector<const Grounding*> groundings = {&grounding};
  Grounding by_anchor;
  if (anchor >= 0) {
    refexp.target = tree.relations[tree.goal].object;
    ELS_ASSIGN_OR_RETURN(g, Ground(refexp, candidates, features, *models.what, *models.where, grounding_options));
    by_anchor = std::move(g);
    groundings.push_back(&by_anchor);
  }
  auto candidate = [&](int i) {
    return i >= first ? Format("proposal %d", i - first + 1)
                      : std::string(in_hand ? "the box in the gripper" : "the box where the hand let go");
  };
  for (const Grounding* g : groundings)
    if (g->ambiguous) {
      const int o = g->referent;
      const Assignment &a = g->ranked[0], &b = g->ranked[1];
      return FailedPrecondition(Format("%s is ambiguous: %s (score %.3f) or %s (score %.3f); which one is meant?",
                                       phrase(o).c_str(), candidate(a.boxes[o]).c_str(), a.score,
                                       candidate(b.boxes[o]).c_str(), b.score));
    }
  const Assignment& best = grounding.ranked[0];
  const int chosen = best.boxes[object];
  if (in_hand && chosen == 0 && anchor < 0) return FailedPrecondition(phrase(object) + " is in the hand already");
  if (in_hand && chosen != 0)
    return FailedPrecondition(phrase(object) +
                              " is on the table, and the hand is full; put down what it holds first");
  Grounded g;
  g.picking = !in_hand;
  g.seen.object = candidates[chosen];
  // The anchor where the object's reading puts it, else as its own
  // grounding has it (a reading need not use it: "put it in the bowl").
  const Assignment* anchor_best = nullptr;
  if (anchor >= 0) anchor_best = best.boxes[anchor] >= 0 || by_anchor.ranked.empty() ? &best : &by_anchor.ranked[0];
  const int anchor_box = anchor >= 0 ? anchor_best->boxes[anchor] : -1;
  if (anchor >= 0 && anchor_box < 0)
    return FailedPrecondition("nothing on the table fits " + phrase(anchor) +
                              " (D_A 0.4 or more, in the robot camera's view)");
  if (anchor >= 0) {
    g.seen.anchor = candidates[anchor_box];
    g.seen.anchor_is_bowl = tree.objects[anchor].attributes.shape == "bowl";
  }
  for (size_t i = 0; i < candidates.size(); ++i)
    if (static_cast<int>(i) != anchor_box && static_cast<int>(i) != chosen) g.seen.others.push_back(candidates[i]);
  if (in_hand) g.object_truth = world.held();
  const Eigen::Vector3d& o = g.seen.object.center;
  report.perceived =
      in_hand ? Format("perceived: %s in the gripper (D_A %.3f)", phrase(object).c_str(), best.unary[object])
              : Format("perceived: %s at (%.2f, %.2f) (D_A %.3f)", phrase(object).c_str(), o.x(), o.y(),
                       best.unary[object]);
  if (anchor >= 0) {
    const Eigen::Vector3d& a = g.seen.anchor.center;
    report.anchor = g.seen.anchor;
    report.perceived +=
        Format("; %s at (%.2f, %.2f) (D_A %.3f)", phrase(anchor).c_str(), a.x(), a.y(), anchor_best->unary[anchor]);
  }
  report.perceived += Format(" among %zu proposals", sight.proposals.size());
  return g;
}

// The simulator's objects at the grounded boxes, for the planner's measured
// state and the verdict: an error when a box is where the table has none.
Status FindTruths(const ArmWorld& world, const DependencyTree& tree, Grounded& g) {
  if (g.picking) g.object_truth = TruthOf(world, g.seen.object, -1);
  if (g.object_truth < 0)
    return FailedPrecondition(Phrase(tree, tree.mentions[tree.target].object) +
                              " was grounded where the table has no object");
  if (const int anchor = AnchorOf(tree); anchor >= 0) {
    g.anchor_truth = TruthOf(world, g.seen.anchor, g.object_truth);
    if (g.anchor_truth < 0) return FailedPrecondition(Phrase(tree, anchor) + " was grounded where the table has no object");
  }
  return Status::Ok();
}

// The verdict again from a new look at the table, as the paper uses its
// detectors for a reward: the two phrases grounded over the proposals, D_S
// on their boxes ("in" by the relation rule on the seen boxes, "on" as off
// the table over the anchor; whether it rests on the table is not judged).
// The arm looks where it let go (SeeReleased); a pronoun for the moved
// object names that box. Perception's own failures are a failed verdict.
PlacementCheck PerceiveOutcome(ArmWorld& world, Renderer& renderer, const DependencyTree& tree,
                               const InstructionModels& models, const InstructionOptions& options, const Box& carried,
                               FeatureMap& map, InstructionReport& report) {
  // What the hand let go: the carried box as last seen, where the hand is.
  Box released = carried;
  released.center.head<2>() = world.ToolPose().translation().head<2>() / world.setup().scale_m;
  InstructionOptions look = options;
  if (tree.mentions[tree.target].pronoun) look.discourse = {released};
  InstructionReport after;
  PlacementCheck check;
  StatusOr<Grounded> g = Perceive(world, renderer, tree, models, look, map, after, released);
  report.camera = after.camera;
  report.rgb = std::move(after.rgb);
  if (!g.ok()) {
    check.verdict = g.status().message();
    return check;
  }
  if (!g->picking) {
    check.verdict = "it is seen still in the hand";
    return check;
  }
  const Box &o = g->seen.object, &a = g->seen.anchor;
  const int object = tree.mentions[tree.target].object;
  const std::string& relation = report.relation;
  const std::string where = std::string(RelationPhrase(relation)) + " " + Phrase(tree, AnchorOf(tree));
  if (relation == "in") {
    const std::optional<Shape> shape = ParseShape(tree.objects[object].attributes.shape);
    Object seen_object =
        MakeObject(shape.value_or(Shape::kCube), Color::kGray, SizeClass::kSmall, Material::kRubber, 0, 0, 0);
    Object seen_anchor = MakeObject(Shape::kBowl, Color::kGray, SizeClass::kSmall, Material::kRubber, 0, 0, 0);
    seen_object.box = o;
    seen_anchor.box = a;
    check.success = g->seen.anchor_is_bowl && Holds("in", seen_object, seen_anchor);
    check.verdict = Format("%s is%s seen %s", Phrase(tree, object).c_str(), check.success ? "" : " not", where.c_str());
    return check;
  }
  if (relation == "on") {
    // The anchor's proposal may hold both; the object is off the table over it.
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-a.yaw_rad) * (o.center - a.center).head<2>();
    const double bottom = o.center.z() - o.half_extents.z();
    check.success = (d.array().abs() <= a.half_extents.head<2>().array()).all() && bottom > 0.2;
    check.verdict = Format("%s is%s seen on %s, its bottom %.2f units over the table", Phrase(tree, object).c_str(),
                           check.success ? "" : " not", Phrase(tree, AnchorOf(tree)).c_str(), bottom);
    return check;
  }
  StatusOr<double> p = models.where->TrustedProbability(relation, o, a);
  if (!p.ok()) {
    check.verdict = p.status().message();
    return check;
  }
  check.success = *p >= 0.5;
  check.verdict = Format("D_S %.2f that %s is %s", *p, Phrase(tree, object).c_str(), where.c_str());
  return check;
}

}  // namespace

Status CheckInstruction(const DependencyTree& tree) {
  if (tree.kind == UtteranceKind::kInstruction) return Status::Ok();
  return InvalidArgument("not an instruction (\"put the red cube left of the green bowl\"); a " +
                         std::string(Name(tree.kind)) + " goes to " +
                         (tree.kind == UtteranceKind::kDescription ? "afford" : "ground"));
}

Status FollowInstruction(ArmWorld& world, const KinematicChain& chain, Renderer& renderer, const DependencyTree& tree,
                         const InstructionModels& models, const InstructionOptions& options, FeatureMap& map,
                         InstructionReport& report) {
  ELS_RETURN_IF_ERROR(CheckInstruction(tree));
  const bool pick_only = tree.goal < 0;
  if (!pick_only) report.relation = tree.relations[tree.goal].name;
  const std::string& relation = report.relation;
  if (!pick_only && !models.placement->Knows(relation) && relation != "in" && relation != "on")
    return FailedPrecondition(Format("the arm cannot put something \"%s\" another: the %s where model has not learned it",
                                     std::string(RelationPhrase(relation)).c_str(), Name(options.space)));
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(grounded, Perceive(world, renderer, tree, models, options, map, report));
  ELS_RETURN_IF_ERROR(FindTruths(world, tree, grounded));
  if (options.say) options.say(report.perceived);
  auto progress = [&](const std::string& line) {
    if (options.say) options.say("  " + line);
    report.steps.push_back(line);
  };
  // An object on the table is picked first; a grasp that fails is seen by
  // the hand, and the table perceived again for one more try.
  for (int attempt = 1; grounded.picking; ++attempt) {
    ToolController picker(world, chain, grounded.object_truth);
    GraspOptions grasp;
    grasp.interrupted = options.interrupted;
    grasp.after_step = options.after_step;
    std::vector<Box> around = grounded.seen.others;
    if (!pick_only) around.push_back(grounded.seen.anchor);
    ++report.grasps;
    StatusOr<GraspReport> picked = Pick(picker, grounded.seen.object, around, grasp);
    if (!picked.ok())
      return Status(picked.status().code(),
                    "cannot pick up the " + tree.objects[tree.mentions[tree.target].object].attributes.Describe() +
                        ": " + picked.status().message());
    report.grasp = *picked;
    progress(Format("grasp %d: %s (%.0f N)", attempt, picked->verdict.c_str(), picked->plan.force_n));
    if (picked->held) break;
    if (attempt == 2) return FailedPrecondition("the grasp failed twice: " + picked->verdict);
    world.SetFingers(world.MaxFingerGap());
    ELS_ASSIGN_OR_RETURN(again, Perceive(world, renderer, tree, models, options, map, report));
    grounded = again;
    ELS_RETURN_IF_ERROR(FindTruths(world, tree, grounded));
    if (options.say) options.say(report.perceived);
  }
  const int object = grounded.object_truth;
  if (pick_only) {
    const std::string name = world.CurrentScene().object(object).Description();
    report.check.success = world.held() == object;
    report.check.verdict = report.check.success ? "the " + name + " is in the hand" : "the hand does not hold the " + name;
    // The hand's own sense: the fingers' gap.
    report.seen.success = report.grasp.held;
    report.seen.verdict = Format("the fingers stay %.0f mm apart", report.grasp.gap_m * 1000);
  } else {
    ToolController tool(world, chain, object);
    PlacementOptions placement;
    placement.space = options.space;
    placement.seed = options.seed;
    placement.interrupted = options.interrupted;
    placement.progress = progress;
    placement.after_step = options.after_step;
    ELS_ASSIGN_OR_RETURN(placed, PlaceHeldObject(tool, relation, grounded.seen, *models.placement, placement));
    report.placement = placed;
    report.check = CheckPlacement(world, object, grounded.anchor_truth, relation);
    report.seen = PerceiveOutcome(world, renderer, tree, models, options, grounded.seen.object, map, report);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  report.placed = world.CurrentScene().object(object).box;
  report.final_position = report.placed.center;
  report.final_position_m = world.ObjectPosition(object);
  return Status::Ok();
}

}  // namespace els
