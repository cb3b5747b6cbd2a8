// Following an instruction ("put the red cube left of the green bowl") at
// the robot's table: perceive, ground, place, judge.
//
// The table is rendered from the robot's camera (control/table_world.h) and
// fused into a feature map; the held box is found under the tool and cut out
// (control/table_perception.h); the instruction's two phrases are grounded
// jointly over that box and the proposals (D_A, and D_S for any relation of
// the phrases; the goal relation is left out, it does not hold yet). An
// object on the table is picked up first (control/grasp.h) when the hand is
// empty. The placement (control/placement.h) then moves it, and the
// simulator's state gives the verdict. Not thread-safe:
// it drives `world`.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/grasp.h"
#include "control/placement.h"
#include "lang/base/status.h"
#include "lang/dependency_tree.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "world/space.h"

namespace els {

class ArmWorld;
class KinematicChain;
class Renderer;
class WhatModel;
class WhereModel;

/// The learned models an instruction needs; all must be set.
struct InstructionModels {
  const WhatModel* what = nullptr;         // D_A for RGB-D maps: perception is always 3D
  const WhereModel* where = nullptr;       // the 3D D_S: grounding the phrases
  const WhereModel* placement = nullptr;   // D_S and G_S of the planner's space
};

struct InstructionOptions {
  Space space = Space::k3d;  // the planner's: 2D is the paper's baseline
  uint64_t seed = 0;
  bool camera_frame = false;  // read the phrases' spatial words as seen from the robot camera
  bool arm_in_view = false;   // render the arm in the camera's images (a real robot masks itself out)
  std::function<void(const std::string&)> say;  // each step's line as it happens; may be empty
  std::function<bool()> interrupted;            // may be empty
  std::function<Status()> after_step;           // after every control step (frames); may be empty
  std::vector<Box> discourse;  // what an "it" from before the instruction names (scene units)
};

/// What was done, filled as it happens: after a failure it holds the steps
/// that were taken (perceived is empty if perception did not finish).
struct InstructionReport {
  std::string relation;   // the goal relation's canonical name
  std::string perceived;  // one line: the phrases' boxes and scores
  Camera camera;          // the robot camera's last view that was perceived
  ImageRgb8 rgb;
  Box anchor;             // the grounded anchor's box, scene units
  int grasps = 0;         // grasps tried (the object was on the table)
  GraspReport grasp;      // the last one
  std::vector<std::string> steps;  // the grasps' and the placement's progress lines
  PlacementReport placement;
  PlacementCheck check;   // the simulator's verdict
  PlacementCheck seen;    // the verdict from perception after the placement (the hand's, after a pick)
  Eigen::Vector3d final_position = Eigen::Vector3d::Zero();    // the object's, scene units
  Box placed;                                                  // the object's box at the end, scene units
  Eigen::Vector3d final_position_m = Eigen::Vector3d::Zero();  // the table frame, metres
  double seconds = 0;     // wall time of it all
};

/// InvalidArgument, naming where the utterance goes instead, unless `tree`
/// is an instruction.
Status CheckInstruction(const DependencyTree& tree);

/// Carries out `tree` (an instruction) in `world`; the perceived view is
/// fused into `map`, which should be empty and over RobotMapGrid().
Status FollowInstruction(ArmWorld& world, const KinematicChain& chain, Renderer& renderer, const DependencyTree& tree,
                         const InstructionModels& models, const InstructionOptions& options, FeatureMap& map,
                         InstructionReport& report);

}  // namespace els
