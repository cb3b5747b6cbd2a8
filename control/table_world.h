// The instruction-following table, as in the paper: the iiwa behind a table,
// a small red rubber cube held 9 cm above a large green rubber bowl (high
// enough for the robot camera to see the bowl's back rim under it), and
// seeded CLEVR objects as distractors; 7 cm per scene unit (a small cube is
// 4.9 cm wide).
//
// With an empty hand the cube stands on the table like a distractor and
// the open fingers wait where they would have held it. The arm's base
// stands at scene (0, 8.5) facing -y (towards the reference viewer), where
// the tool pointing down reaches all of the goal workspace (kWorkspaceLo,
// kWorkspaceHi; `robot reach`, control/reach.h, maps it); goals are still
// checked by IK. Objects are set out in its middle (kSetOutLo, kSetOutHi),
// a unit or more from its edges, so that a relation to any of them has
// room: the bowl nearer the centre; distractors (neither red nor green, so
// the default instruction stays unambiguous) and an unheld cube clear of
// each other and of the bowl. Object 0 is the cube, 1 the bowl.
#pragma once

#include <memory>

#include "control/kinematic_chain.h"
#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "world/arm_world.h"

namespace els {

struct TableWorldOptions {
  uint64_t seed = 0;
  int distractors = 0;      // 0 to 4
  bool hand_empty = false;  // the cube starts on the table too, the fingers open over the bowl
  Shape shape = Shape::kCube;  // the small red object's (a sphere or cylinder only with an empty hand)
  bool cube_first = false;     // the first distractor is a cube (its other draws as without)
};

inline constexpr double kTableScale = 0.07;  // metres per scene unit
inline const Eigen::Vector2d kWorkspaceLo{-3.75, -2.5}, kWorkspaceHi{3.75, 2.5};  // goals
inline const Eigen::Vector2d kSetOutLo{-3, -1.5}, kSetOutHi{3, 1.5};        // objects at the start

/// The base pose and table of every table world (no posture yet).
ArmSetup TableArmSetup();

/// The robot camera's map: the default grid, 3.2 units high (the cube is
/// held 9 cm over the bowl, up to 2.8 units).
MapGrid RobotMapGrid();

/// The robot's camera (scene units): across the table from the arm, 12
/// units from the table's centre, 30 degrees up, 480 x 320 (the 2D
/// baseline's reference view, vision/flat_space.h).
Camera RobotCamera();

StatusOr<std::unique_ptr<ArmWorld>> MakeTableWorld(const Robot& robot, const KinematicChain& chain,
                                                   const TableWorldOptions& options);

}  // namespace els
