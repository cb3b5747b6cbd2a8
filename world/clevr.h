// Import of scenes in the official CLEVR scene JSON schema.
//
// A CLEVR file holds {"scenes": [{"image_index", "objects": [{"shape",
// "color", "size", "material", "3d_coords", "rotation"}], "directions":
// {"behind": [x, y, z], ...}}]}. CLEVR's axes follow its camera, so the
// import turns the scene about z until CLEVR's "behind" is +y (and so its
// "left" is -x), and stands each object on the ground (z = half-height).
// CLEVR passes its rotation in degrees to a Blender field in radians, so the
// object's real yaw is `rotation` read as radians; the import does the same.
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"
#include "world/scene.h"

namespace els {

/// The scene at position `index` of the file's "scenes" array.
StatusOr<Scene> ClevrSceneFromJson(std::string_view text, const std::string& source, int index);
StatusOr<Scene> ImportClevrScene(const std::string& path, int index);

}  // namespace els
