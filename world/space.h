// Space: where spatial reasoning happens, in the world's 3D frame or in the
// image plane of one reference view (the paper's 2D baseline, --space 2d).
#pragma once

namespace els {

enum class Space { k3d, k2d };

inline const char* Name(Space space) { return space == Space::k3d ? "3D" : "2D"; }

}  // namespace els
