#include "world/scene_json.h"

#include <algorithm>
#include <filesystem>

#include "lang/base/file.h"
#include "lang/base/format.h"
#include "lang/base/json_reader.h"
#include "lang/base/json_text.h"

namespace els {
namespace {

using json_reader::Json;
using json_reader::Node;

Json Array(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

StatusOr<Eigen::Vector3d> Vector3(const Node& object, const std::string& field) {
  ELS_ASSIGN_OR_RETURN(node, object.Field(field));
  ELS_ASSIGN_OR_RETURN(values, node.Numbers(3));
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

StatusOr<Object> ReadObject(const Node& node) {
  Object o;
  ELS_ASSIGN_OR_RETURN(shape, node.Field("shape"));
  ELS_ASSIGN_OR_RETURN(color, node.Field("color"));
  ELS_ASSIGN_OR_RETURN(size, node.Field("size"));
  ELS_ASSIGN_OR_RETURN(material, node.Field("material"));
  ELS_ASSIGN_OR_RETURN(s, shape.Enumerated<Shape>(ShapeNames(), ParseShape));
  ELS_ASSIGN_OR_RETURN(c, color.Enumerated<Color>(ColorNames(), ParseColor));
  ELS_ASSIGN_OR_RETURN(z, size.Enumerated<SizeClass>(SizeNames(), ParseSize));
  ELS_ASSIGN_OR_RETURN(m, material.Enumerated<Material>(MaterialNames(), ParseMaterial));
  o.shape = s;
  o.color = c;
  o.size = z;
  o.material = m;
  ELS_ASSIGN_OR_RETURN(center, Vector3(node, "center"));
  ELS_ASSIGN_OR_RETURN(half, Vector3(node, "half_extents"));
  ELS_ASSIGN_OR_RETURN(yaw_node, node.Field("yaw_rad"));
  ELS_ASSIGN_OR_RETURN(yaw, yaw_node.Number());
  o.box = {center, half, yaw};
  if (const std::string problem = BoxProblem(o.box); !problem.empty()) return node.Error(problem);
  return o;
}

}  // namespace

std::string SceneToJson(const Scene& scene) {
  Json objects = Json::array();
  for (const Object& o : scene.objects()) {
    Json j;
    j["shape"] = Name(o.shape);
    j["color"] = Name(o.color);
    j["size"] = Name(o.size);
    j["material"] = Name(o.material);
    j["center"] = Array(o.box.center);
    j["half_extents"] = Array(o.box.half_extents);
    j["yaw_rad"] = o.box.yaw_rad;
    objects.push_back(std::move(j));
  }
  Json doc;
  doc["format"] = "els-scene";
  doc["version"] = 1;
  doc["objects"] = std::move(objects);
  return DumpJson(doc, 1) + "\n";
}

StatusOr<Scene> SceneFromJson(std::string_view text, const std::string& source) {
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_RETURN_IF_ERROR(root.ExpectFormat("els-scene"));
  ELS_ASSIGN_OR_RETURN(objects, root.Field("objects"));
  ELS_ASSIGN_OR_RETURN(n, objects.ArraySize());
  if (n > kMaxSceneObjects)
    return objects.Error(Format("%zu objects; a scene holds at most %zu", n, kMaxSceneObjects));
  Scene scene;
  for (size_t i = 0; i < n; ++i) {
    ELS_ASSIGN_OR_RETURN(object, ReadObject(objects.At(i)));
    scene.Add(std::move(object));
  }
  return scene;
}

Status SaveScene(const Scene& scene, const std::string& path) {
  // Never a file that LoadScene would refuse.
  for (size_t i = 0; i < scene.size(); ++i)
    if (const std::string problem = BoxProblem(scene.object(i).box); !problem.empty())
      return InvalidArgument(InFile(path, Format("not written: object %zu: %s", i + 1, problem.c_str())));
  return WriteFile(path, SceneToJson(scene));
}

StatusOr<Scene> LoadScene(const std::string& path) {
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  return SceneFromJson(text, path);
}

StatusOr<std::vector<std::string>> SplitSceneDirs(const std::string& split_dir) {
  std::error_code error;
  std::vector<std::string> dirs;
  for (const auto& entry : std::filesystem::directory_iterator(split_dir, error)) {
    if (entry.path().filename().string().starts_with(".")) continue;  // a scene still being written
    if (std::filesystem::exists(entry.path() / "scene.json")) dirs.push_back(entry.path().string());
  }
  if (error) return NotFound(InFile(split_dir, "cannot list: " + error.message()));
  if (dirs.empty()) return NotFound(InFile(split_dir, "no scenes (*/scene.json) here; see \"dataset generate\""));
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

StatusOr<std::vector<Scene>> LoadSplitScenes(const std::string& split_dir) {
  ELS_ASSIGN_OR_RETURN(dirs, SplitSceneDirs(split_dir));
  std::vector<Scene> scenes;
  for (const std::string& dir : dirs) {
    ELS_ASSIGN_OR_RETURN(scene, LoadScene(dir + "/scene.json"));
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

}  // namespace els
