// The paper's Table 3: "put the red cube REL the green bowl" on seeded
// tables (control/table_world.h), for each of seven relations, with the 3D
// planner and the 2D baseline; success by the simulator's verdict, and
// again by perception's (control/instruction.h).
//
// The pick-and-place table: every object starts on the table; a small red
// cube, sphere or cylinder is picked up and put by each relation of the
// bowl ("in" too) and of the table's first distractor (named by its size,
// colour and shape; not "in"), and "on" that distractor drawn as a cube
// (where physics decides whether it stays).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "control/instruction.h"
#include "repl/eval/hooks.h"
#include "world/attributes.h"

namespace els {

class ArmWorld;
struct Robot;

/// The relations of the paper's table, in its order.
const std::vector<std::string>& Table3Relations();

struct Table3Options {
  int trials = 5;       // tables per relation: seeds seed .. seed + trials - 1
  int distractors = 2;  // per table
  uint64_t seed = 0;
  bool camera_frame = false;  // as InstructionOptions
  std::vector<Space> spaces{Space::k3d, Space::k2d};
  std::vector<std::string> relations = Table3Relations();
  bool pick_and_place = false;
  std::vector<Shape> shapes{Shape::kCube, Shape::kSphere, Shape::kCylinder};  // moved, when picking
};

struct Table3Trial {
  std::string group;  // pick and place: "cube / bowl", "sphere / object", ...; else empty
  std::string relation;
  Space space = Space::k3d;
  int trial = 0;  // 0-based; its table's seed is Table3Options::seed + trial
  bool success = false;
  bool grasp_failed = false;  // the object never came up in the fingers
  std::string outcome;  // the verdict, or why the instruction failed
  bool judged = false;            // it ran to a verdict
  bool perceived_success = false;  // the verdict from perception (InstructionReport::seen)
  std::string perceived;           // its reason
};

struct Table3 {
  std::vector<Table3Trial> trials;  // relation by relation, each space's trials in turn
  double slowest_seconds = 0;       // of one trial
  std::unique_ptr<ArmWorld> last_world;  // the last trial's table, as it ended
  int Count(const std::function<bool(const Table3Trial&)>& which) const;
  int Successes(const std::string& relation, Space space) const;
  int Successes(Space space) const;
  /// Of one group (pick and place): successes and trials.
  int GroupSuccesses(const std::string& group, Space space) const;
  int GroupTrials(const std::string& group, Space space) const;
  int GraspFailures(Space space) const;
  /// Trials judged, and of them those whose two verdicts agree.
  int Judged(Space space) const;
  int Agreements(Space space) const;
};

/// `models3d` and `models2d` for the two planners; `on_trial` (may be
/// empty) hears each trial as it ends.
StatusOr<Table3> RunTable3(const Robot& robot, const KinematicChain& chain, Renderer& renderer,
                           const InstructionModels& models3d, const InstructionModels& models2d,
                           const Table3Options& options, const EvalHooks& hooks,
                           const std::function<void(const Table3Trial&)>& on_trial);

}  // namespace els
