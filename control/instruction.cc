#include "control/instruction.h"

#include <chrono>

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
#include "world/where_model.h"

namespace els {
namespace {

Eigen::Vector3d InScene(const ArmWorld& world, const Eigen::Vector3d& p_W) { return p_W / world.setup().scale_m; }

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
  int object_truth = -1;   // the simulator's objects the boxes are
  int anchor_truth = -1;
};

StatusOr<Grounded> Perceive(ArmWorld& world, Renderer& renderer, const DependencyTree& tree,
                            const InstructionModels& models, const InstructionOptions& options, FeatureMap& map,
                            InstructionReport& report) {
  const Relation& goal = tree.relations[tree.goal];
  const int object = tree.mentions[tree.target].object, anchor = tree.mentions[goal.object].object;
  // Render the table from the robot's camera and lift it into the map.
  const Camera camera = RobotCamera();
  Frame frame;
  map.Clear();
  ELS_RETURN_IF_ERROR(renderer.Render(world.CurrentScene(), camera, frame));
  ELS_RETURN_IF_ERROR(map.Fuse(frame.rgb, frame.depth, camera));
  report.camera = camera;
  report.rgb = frame.rgb;
  ELS_ASSIGN_OR_RETURN(sight, SeeTable(map, HandOf(world)));
  const int first = sight.holding ? 1 : 0;  // candidates[0] is the held box when there is one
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
  auto phrase = [&](int o) { return "\"the " + tree.objects[o].attributes.Describe() + "\""; };
  if (grounding.ranked.empty())
    return FailedPrecondition("nothing on the table fits " + phrase(object) + " and " + phrase(anchor) +
                              " (D_A 0.4 or more for each, in the robot camera's view)");
  // Either phrase may be the ambiguous one: ground with each as the referent.
  refexp.target = goal.object;
  ELS_ASSIGN_OR_RETURN(by_anchor, Ground(refexp, candidates, features, *models.what, *models.where, grounding_options));
  auto candidate = [&](int i) {
    return i < first ? std::string("the box in the gripper") : Format("proposal %d", i - first + 1);
  };
  for (const Grounding* g : {&grounding, &by_anchor})
    if (g->ambiguous) {
      const int o = g->referent;
      const Assignment &a = g->ranked[0], &b = g->ranked[1];
      return FailedPrecondition(Format("%s is ambiguous: %s (score %.3f) or %s (score %.3f); which one is meant?",
                                       phrase(o).c_str(), candidate(a.boxes[o]).c_str(), a.score,
                                       candidate(b.boxes[o]).c_str(), b.score));
    }
  const Assignment& best = grounding.ranked[0];
  const int chosen = best.boxes[object];
  if (sight.holding && chosen != 0)
    return FailedPrecondition(phrase(object) +
                              " is on the table, and the hand is full; put down what it holds first");
  Grounded g;
  g.picking = !sight.holding;
  g.seen.object = candidates[chosen];
  g.seen.anchor = candidates[best.boxes[anchor]];
  g.seen.anchor_is_bowl = tree.objects[anchor].attributes.shape == "bowl";
  for (size_t i = 0; i < candidates.size(); ++i)
    if (static_cast<int>(i) != best.boxes[anchor] && static_cast<int>(i) != chosen)
      g.seen.others.push_back(candidates[i]);
  g.object_truth = sight.holding ? world.held() : TruthOf(world, g.seen.object, -1);
  g.anchor_truth = TruthOf(world, g.seen.anchor, g.object_truth);
  if (g.object_truth < 0) return FailedPrecondition(phrase(object) + " was grounded where the table has no object");
  if (g.anchor_truth < 0) return FailedPrecondition(phrase(anchor) + " was grounded where the table has no object");
  const Eigen::Vector3d& a = g.seen.anchor.center;
  const Eigen::Vector3d& o = g.seen.object.center;
  report.anchor = g.seen.anchor;
  report.perceived =
      (sight.holding ? Format("perceived: %s in the gripper (D_A %.3f)", phrase(object).c_str(), best.unary[object])
                     : Format("perceived: %s at (%.2f, %.2f) (D_A %.3f)", phrase(object).c_str(), o.x(), o.y(),
                              best.unary[object])) +
      Format("; %s at (%.2f, %.2f) (D_A %.3f) among %zu proposals", phrase(anchor).c_str(), a.x(), a.y(),
             best.unary[anchor], sight.proposals.size());
  return g;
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
  report.relation = tree.relations[tree.goal].name;
  const std::string& relation = report.relation;
  if (!models.placement->Knows(relation) && relation != "in")
    return FailedPrecondition(Format("the arm cannot put something \"%s\" another: the %s where model has not learned it",
                                     std::string(RelationPhrase(relation)).c_str(), Name(options.space)));
  const auto started = std::chrono::steady_clock::now();
  ELS_ASSIGN_OR_RETURN(grounded, Perceive(world, renderer, tree, models, options, map, report));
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
    around.push_back(grounded.seen.anchor);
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
    if (options.say) options.say(report.perceived);
  }
  ToolController tool(world, chain, grounded.object_truth);
  const int object = grounded.object_truth;
  PlacementOptions placement;
  placement.space = options.space;
  placement.seed = options.seed;
  placement.interrupted = options.interrupted;
  placement.progress = progress;
  placement.after_step = options.after_step;
  ELS_ASSIGN_OR_RETURN(placed, PlaceHeldObject(tool, relation, grounded.seen, *models.placement, placement));
  report.placement = placed;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  report.check = CheckPlacement(world, object, grounded.anchor_truth, relation);
  report.placed = world.CurrentScene().object(object).box;
  report.final_position = report.placed.center;
  report.final_position_m = world.ObjectPosition(object);
  return Status::Ok();
}

}  // namespace els
