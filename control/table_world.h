// The instruction-following table, as in the paper: the iiwa behind a table,
// a small red rubber cube held right above a large green rubber bowl, and
// seeded CLEVR objects as distractors; 0.1 m per scene unit.
//
// The arm's base stands at scene (0, 5.5) facing -y (towards the reference
// viewer), so the workspace it reaches with the tool pointing down is the
// band |x| <= 3, |y| <= 1.5 of the table. The bowl is drawn within
// |x| <= 1.5, |y| <= 0.5; distractors (neither red nor green, so the
// default instruction stays unambiguous) anywhere in the workspace, 3 cm
// clear of each other and of the bowl. Object 0 is the cube, 1 the bowl.
#pragma once

#include <memory>

#include "control/kinematic_chain.h"
#include "lang/status.h"
#include "world/arm_world.h"

namespace els {

struct TableWorldOptions {
  uint64_t seed = 0;
  int distractors = 0;  // 0 to 4
};

inline const Eigen::Vector2d kWorkspaceLo{-3, -1.5}, kWorkspaceHi{3, 1.5};

/// The base pose and table of every table world (no posture yet).
ArmSetup TableArmSetup();

StatusOr<std::unique_ptr<ArmWorld>> MakeTableWorld(const Robot& robot, const KinematicChain& chain,
                                                   const TableWorldOptions& options);

}  // namespace els
