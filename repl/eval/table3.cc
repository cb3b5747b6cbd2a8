#include "repl/eval/table3.h"

#include <algorithm>
#include <chrono>

#include "control/table_world.h"
#include "lang/lexicon.h"
#include "lang/parser.h"
#include "world/arm_world.h"

namespace els {

const std::vector<std::string>& Table3Relations() {
  static const std::vector<std::string> relations = {"left", "left-behind", "left-front", "right",
                                                     "right-behind", "right-front", "in"};
  return relations;
}

int Table3::Successes(const std::string& relation, Space space) const {
  return static_cast<int>(std::count_if(trials.begin(), trials.end(), [&](const Table3Trial& t) {
    return t.relation == relation && t.space == space && t.success;
  }));
}

int Table3::Successes(Space space) const {
  return static_cast<int>(std::count_if(trials.begin(), trials.end(),
                                        [&](const Table3Trial& t) { return t.space == space && t.success; }));
}

StatusOr<Table3> RunTable3(const Robot& robot, const KinematicChain& chain, Renderer& renderer,
                           const InstructionModels& models3d, const InstructionModels& models2d,
                           const Table3Options& options, const EvalHooks& hooks,
                           const std::function<void(const Table3Trial&)>& on_trial) {
  Table3 table;
  FeatureMap map(RobotMapGrid());
  for (const std::string& relation : options.relations) {
    const std::string text = "put the red cube " + std::string(RelationPhrase(relation)) + " the green bowl";
    ELS_ASSIGN_OR_RETURN(tree, ParseUtterance(text));
    for (Space space : options.spaces) {
      for (int t = 0; t < options.trials; ++t) {
        if (hooks.Interrupted()) return Interrupted();
        ELS_ASSIGN_OR_RETURN(world, MakeTableWorld(robot, chain, {options.seed + static_cast<uint64_t>(t),
                                                                  options.distractors}));
        world->Step(24);
        InstructionOptions instruction;
        instruction.space = space;
        instruction.seed = options.seed;
        instruction.camera_frame = options.camera_frame;
        instruction.interrupted = hooks.interrupted;
        InstructionReport report;
        map.Clear();
        const auto started = std::chrono::steady_clock::now();
        Status s = FollowInstruction(*world, chain, renderer, tree, space == Space::k2d ? models2d : models3d,
                                     instruction, map, report);
        table.slowest_seconds =
            std::max(table.slowest_seconds,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        if (s.code() == StatusCode::kInterrupted) return s;
        Table3Trial trial{relation, space, t, s.ok() && report.check.success, s.ok() ? report.check.verdict : s.message()};
        if (on_trial) on_trial(trial);
        table.trials.push_back(std::move(trial));
        table.last_world = std::move(world);
      }
    }
  }
  return table;
}

}  // namespace els
