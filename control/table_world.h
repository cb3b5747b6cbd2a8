// The instruction-following table, as in the paper: the iiwa behind a table,
// a small red rubber cube held right above a large green rubber bowl, and
// seeded CLEVR objects as distractors; 7 cm per scene unit (a small cube is
// 4.9 cm wide).
//
// The arm's base stands at scene (0, 7.7) facing -y (towards the reference
// viewer), so the workspace it reaches with the tool pointing down, 0.4 to
// 0.68 m in front of it, is about the band |x| <= 3, |y| <= 2 of the table
// (goals are kept within |x| <= 3.5, |y| <= 2.5 and checked by IK). The
// bowl is drawn within |x| <= 1.5, |y| <= 0.7; distractors (neither red nor green, so the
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

inline constexpr double kTableScale = 0.07;  // metres per scene unit
inline const Eigen::Vector2d kWorkspaceLo{-3.5, -2.5}, kWorkspaceHi{3.5, 2.5};

/// The base pose and table of every table world (no posture yet).
ArmSetup TableArmSetup();

StatusOr<std::unique_ptr<ArmWorld>> MakeTableWorld(const Robot& robot, const KinematicChain& chain,
                                                   const TableWorldOptions& options);

}  // namespace els
