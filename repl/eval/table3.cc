#include "repl/eval/table3.h"

#include <algorithm>
#include <chrono>

#include "control/table_world.h"
#include "lang/base/format.h"
#include "lang/lexicon.h"
#include "lang/parser.h"
#include "world/attributes.h"
#include "world/arm_world.h"

namespace els {

const std::vector<std::string>& Table3Relations() {
  static const std::vector<std::string> relations = {"left", "left-behind", "left-front", "right",
                                                     "right-behind", "right-front", "in"};
  return relations;
}

int Table3::Count(const std::function<bool(const Table3Trial&)>& which) const {
  return static_cast<int>(std::count_if(trials.begin(), trials.end(), which));
}

int Table3::Successes(const std::string& relation, Space space) const {
  return Count([&](const Table3Trial& t) { return t.relation == relation && t.space == space && t.success; });
}

int Table3::Successes(Space space) const {
  return Count([&](const Table3Trial& t) { return t.space == space && t.success; });
}

int Table3::GroupSuccesses(const std::string& group, Space space) const {
  return Count([&](const Table3Trial& t) { return t.group == group && t.space == space && t.success; });
}

int Table3::GroupTrials(const std::string& group, Space space) const {
  return Count([&](const Table3Trial& t) { return t.group == group && t.space == space; });
}

int Table3::GraspFailures(Space space) const {
  return Count([&](const Table3Trial& t) { return t.space == space && t.grasp_failed; });
}

int Table3::Judged(Space space) const {
  return Count([&](const Table3Trial& t) { return t.space == space && t.judged; });
}

int Table3::Agreements(Space space) const {
  return Count([&](const Table3Trial& t) { return t.space == space && t.judged && t.success == t.perceived_success; });
}

StatusOr<Table3> RunTable3(const Robot& robot, const KinematicChain& chain, Renderer& renderer,
                           const InstructionModels& models3d, const InstructionModels& models2d,
                           const Table3Options& options, const EvalHooks& hooks,
                           const std::function<void(const Table3Trial&)>& on_trial) {
  if (options.pick_and_place && options.distractors < 1)
    return InvalidArgument("the pick-and-place table moves things relative to a distractor too: it needs 1 or more");
  Table3 table;
  FeatureMap map(RobotMapGrid());
  // One instruction on one seeded table.
  auto run = [&](const std::string& group, const std::string& relation, Space space, int t,
                 const TableWorldOptions& setup, const std::string& anchor_phrase) -> Status {
    ELS_ASSIGN_OR_RETURN(world, MakeTableWorld(robot, chain, setup));
    world->Step(24);
    std::string anchor = anchor_phrase;
    if (anchor.empty()) {
      const Object other = world->CurrentScene().object(2);
      anchor = Format("the %s %s %s", std::string(Name(other.size)).c_str(), std::string(Name(other.color)).c_str(),
                      std::string(Name(other.shape)).c_str());
    }
    const std::string text = "put the red " + std::string(Name(setup.shape)) + " " +
                             std::string(RelationPhrase(relation)) + " " + anchor;
    ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(text));
    InstructionOptions instruction;
    instruction.space = space;
    instruction.seed = options.seed;
    instruction.camera_frame = options.camera_frame;
    instruction.interrupted = hooks.interrupted;
    InstructionReport report;
    map.Clear();
    const auto started = std::chrono::steady_clock::now();
    Status s = FollowInstruction(*world, chain, renderer, tree, space == Space::k2d ? models2d : models3d, instruction,
                                 map, report);
    table.slowest_seconds =
        std::max(table.slowest_seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    if (s.code() == StatusCode::kInterrupted) return s;
    Table3Trial trial{group, relation, space, t, s.ok() && report.check.success,
                      report.grasps > 0 && !report.grasp.held, s.ok() ? report.check.verdict : s.message(),
                      s.ok(), s.ok() && report.seen.success, report.seen.verdict};
    if (on_trial) on_trial(trial);
    table.trials.push_back(std::move(trial));
    table.last_world = std::move(world);
    return Status::Ok();
  };
  // The anchors: the bowl, the first distractor, and (picking) that
  // distractor drawn as a cube for "on".
  enum class Anchor { kBowl, kObject, kCube };
  const std::vector<Shape> held{Shape::kCube};
  for (Shape shape : options.pick_and_place ? options.shapes : held)
    for (Anchor anchor : {Anchor::kBowl, Anchor::kObject, Anchor::kCube}) {
      if (anchor != Anchor::kBowl && !options.pick_and_place) continue;
      const std::string group =
          options.pick_and_place ? std::string(Name(shape)) + (anchor == Anchor::kBowl     ? " / bowl"
                                                               : anchor == Anchor::kObject ? " / object"
                                                                                           : " / on a cube")
                                 : "";
      const std::vector<std::string> on{"on"};
      for (const std::string& relation : anchor == Anchor::kCube ? on : options.relations) {
        if (relation == "in" && anchor != Anchor::kBowl) continue;
        for (Space space : options.spaces)
          for (int t = 0; t < options.trials; ++t) {
            if (hooks.Interrupted()) return Interrupted();
            TableWorldOptions setup{options.seed + static_cast<uint64_t>(t), options.distractors};
            setup.hand_empty = options.pick_and_place;
            setup.shape = shape;
            setup.cube_first = anchor == Anchor::kCube;
            ELS_RETURN_IF_ERROR(run(group, relation, space, t, setup, anchor == Anchor::kBowl ? "the green bowl" : ""));
          }
      }
    }
  return table;
}

}  // namespace els
