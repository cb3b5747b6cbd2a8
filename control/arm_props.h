// The arm, its fingers and its table as props for the renderer (scene
// units): each link's URDF shapes, balls at its joints, the table top on
// four legs over a floor. A render with them leaves out the ground plane
// (Stage::ground): the table top is drawn instead, in the ground's gray.
#pragma once

#include <vector>

#include "vision/renderer.h"
#include "world/arm_world.h"

namespace els {

std::vector<Prop> ArmProps(const ArmWorld& world);

}  // namespace els
