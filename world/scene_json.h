// The els scene file: a JSON document that round-trips a Scene exactly.
//
//   {"format": "els-scene", "version": 1, "objects": [
//     {"shape": "cube", "color": "red", "size": "large", "material": "metal",
//      "center": [x, y, z], "half_extents": [hx, hy, hz], "yaw_rad": a}, ...]}
//
// Doubles are written in their shortest round-trip form, so save then load
// gives back the same bits. Errors name the file, the JSON path and what was
// expected (syntax errors also the line and column).
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"
#include "world/scene.h"

namespace els {

std::string SceneToJson(const Scene& scene);
/// `source` names the text in error messages (usually its path).
StatusOr<Scene> SceneFromJson(std::string_view text, const std::string& source);

Status SaveScene(const Scene& scene, const std::string& path);
StatusOr<Scene> LoadScene(const std::string& path);

/// The folders directly below `split_dir` (a dataset's train/ or test/)
/// that hold a scene.json, in name order; NotFound when there are none.
StatusOr<std::vector<std::string>> SplitSceneDirs(const std::string& split_dir);

/// The scenes of those folders, in the same order.
StatusOr<std::vector<Scene>> LoadSplitScenes(const std::string& split_dir);

}  // namespace els
