#include "control/instruction.h"

#include <chrono>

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

// The instruction's object and anchor, found by perception in one RGB-D
// image of the robot's camera.
struct Grounded {
  TableView seen;
  int anchor_truth = -1;  // the simulator's object the anchor box is (for the verdict)
};

StatusOr<Grounded> Perceive(ArmWorld& world, Renderer& renderer, const DependencyTree& tree,
                            const InstructionModels& models, const InstructionOptions& options, FeatureMap& map,
                            InstructionReport& report) {
  const Relation& goal = tree.relations[tree.goal];
  const int object = tree.mentions[tree.target].object, anchor = tree.mentions[goal.object].object;
  if (world.held() < 0) return FailedPrecondition("the gripper holds nothing to place");
  // Render the table from the robot's camera and lift it into the map.
  const Camera camera = RobotCamera();
  Frame frame;
  ELS_RETURN_IF_ERROR(renderer.Render(world.CurrentScene(), camera, frame));
  ELS_RETURN_IF_ERROR(map.Fuse(frame.rgb, frame.depth, camera));
  report.camera = camera;
  report.rgb = frame.rgb;
  const Eigen::Isometry3d X_WT = world.ToolPose();
  ELS_ASSIGN_OR_RETURN(sight, SeeTable(map, InScene(world, X_WT.translation()), ToolYaw(X_WT),
                                       kGripOpening / world.setup().scale_m));
  // Ground the two phrases, without the goal (it does not hold yet).
  DependencyTree refexp = tree;
  std::vector<Box> candidates{sight.held};
  for (const Proposal& p : sight.proposals) candidates.push_back(p.box);
  GroundingOptions grounding_options;
  if (options.camera_frame) grounding_options.view = camera;
  grounding_options.discourse = NearestCandidates(options.discourse, candidates);
  for (const Mention& m : tree.mentions)
    if (m.outside && grounding_options.discourse.empty())
      return FailedPrecondition("\"" + tree.words[m.noun].form + "\" names nothing on the table (" +
                                (options.discourse.empty() ? "nothing was named before" : "what was named is not there") +
                                ")");
  std::vector<Eigen::VectorXf> features{sight.held_features};
  for (const Proposal& p : sight.proposals) features.push_back(CropFeatures(map, p.box));
  ELS_ASSIGN_OR_RETURN(grounding, Ground(refexp, candidates, features, *models.what, *models.where, grounding_options));
  auto phrase = [&](int o) { return "\"the " + tree.objects[o].attributes.Describe() + "\""; };
  if (grounding.ranked.empty())
    return FailedPrecondition("nothing on the table fits " + phrase(object) + " and " + phrase(anchor) +
                              " (D_A 0.4 or more for each, in the robot camera's view)");
  // Either phrase may be the ambiguous one: ground with each as the referent.
  refexp.target = goal.object;
  ELS_ASSIGN_OR_RETURN(by_anchor, Ground(refexp, candidates, features, *models.what, *models.where, grounding_options));
  auto candidate = [](int i) { return i == 0 ? std::string("the box in the gripper") : Format("proposal %d", i); };
  for (const Grounding* g : {&grounding, &by_anchor})
    if (g->ambiguous) {
      const int o = g->referent;
      const Assignment &a = g->ranked[0], &b = g->ranked[1];
      return FailedPrecondition(Format("%s is ambiguous: %s (score %.3f) or %s (score %.3f); which one is meant?",
                                       phrase(o).c_str(), candidate(a.boxes[o]).c_str(), a.score,
                                       candidate(b.boxes[o]).c_str(), b.score));
    }
  const Assignment& best = grounding.ranked[0];
  if (best.boxes[object] != 0)
    return FailedPrecondition(phrase(object) + " is on the table, not in the gripper; the arm places only what it holds");
  Grounded g;
  g.seen.object = sight.held;
  g.seen.anchor = candidates[best.boxes[anchor]];
  g.seen.anchor_is_bowl = tree.objects[anchor].attributes.shape == "bowl";
  for (size_t i = 1; i < candidates.size(); ++i)
    if (static_cast<int>(i) != best.boxes[anchor]) g.seen.others.push_back(candidates[i]);
  // The simulator's object under the anchor's box, for the verdict only.
  const Scene truth = world.CurrentScene();
  double nearest = 1e9;
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = (truth.object(i).box.center - g.seen.anchor.center).head<2>().norm();
    if (static_cast<int>(i) != world.held() && d < nearest) nearest = d, g.anchor_truth = static_cast<int>(i);
  }
  if (nearest > 0.5)
    return FailedPrecondition(phrase(anchor) + " was grounded where the table has no object");
  const Eigen::Vector3d& a = g.seen.anchor.center;
  report.anchor = g.seen.anchor;
  report.perceived = Format("perceived: %s in the gripper (D_A %.3f); %s at (%.2f, %.2f) (D_A %.3f) among %zu proposals",
                            phrase(object).c_str(), best.unary[object], phrase(anchor).c_str(), a.x(), a.y(),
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
  ToolController tool(world, chain, world.held());
  const int object = world.held();
  PlacementOptions placement;
  placement.space = options.space;
  placement.seed = options.seed;
  placement.interrupted = options.interrupted;
  placement.progress = [&](const std::string& line) {
    if (options.say) options.say("  " + line);
    report.steps.push_back(line);
  };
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
