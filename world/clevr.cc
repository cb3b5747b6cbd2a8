#include "world/clevr.h"

#include <cmath>
#include <numbers>

#include "lang/base/file.h"
#include "lang/base/format.h"
#include "lang/base/json_reader.h"

namespace els {
namespace {

using json_reader::Node;

StatusOr<Object> ReadClevrObject(const Node& node, double turn_rad) {
  ELS_ASSIGN_OR_RETURN(shape_node, node.Field("shape"));
  ELS_ASSIGN_OR_RETURN(color_node, node.Field("color"));
  ELS_ASSIGN_OR_RETURN(size_node, node.Field("size"));
  ELS_ASSIGN_OR_RETURN(material_node, node.Field("material"));
  ELS_ASSIGN_OR_RETURN(shape, shape_node.Enumerated<Shape>(ShapeNames(), ParseShape));
  ELS_ASSIGN_OR_RETURN(color, color_node.Enumerated<Color>(ColorNames(), ParseColor));
  ELS_ASSIGN_OR_RETURN(size, size_node.Enumerated<SizeClass>(SizeNames(), ParseSize));
  ELS_ASSIGN_OR_RETURN(material, material_node.Enumerated<Material>(MaterialNames(), ParseMaterial));
  ELS_ASSIGN_OR_RETURN(coords_node, node.Field("3d_coords"));
  ELS_ASSIGN_OR_RETURN(coords, coords_node.Numbers(3));
  ELS_ASSIGN_OR_RETURN(rotation_node, node.Field("rotation"));
  ELS_ASSIGN_OR_RETURN(rotation, rotation_node.Number());
  const double c = std::cos(turn_rad), s = std::sin(turn_rad);
  const double x = c * coords[0] - s * coords[1];
  const double y = s * coords[0] + c * coords[1];
  const double yaw = std::remainder(rotation + turn_rad, 2 * std::numbers::pi);
  Object object = MakeObject(shape, color, size, material, x, y, yaw);
  if (const std::string problem = BoxProblem(object.box); !problem.empty()) return node.Error(problem);
  return object;
}

}  // namespace

StatusOr<Scene> ClevrSceneFromJson(std::string_view text, const std::string& source, int index) {
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  ELS_ASSIGN_OR_RETURN(scenes, root.Field("scenes"));
  ELS_ASSIGN_OR_RETURN(count, scenes.ArraySize());
  if (index < 0 || static_cast<size_t>(index) >= count) {
    return NotFound(InFile(source, "no scene at index " + std::to_string(index) + "; the file has " +
                                       std::to_string(count) + " scene" + (count == 1 ? "" : "s") +
                                       (count ? " (0.." + std::to_string(count - 1) + ")" : "")));
  }
  const Node scene_node = scenes.At(static_cast<size_t>(index));
  ELS_ASSIGN_OR_RETURN(directions, scene_node.Field("directions"));
  ELS_ASSIGN_OR_RETURN(behind_node, directions.Field("behind"));
  ELS_ASSIGN_OR_RETURN(behind, behind_node.Numbers(3));
  if (std::hypot(behind[0], behind[1]) < 1e-6) return behind_node.Error("direction is vertical");
  // Turn CLEVR's "behind" onto +y.
  const double turn = std::numbers::pi / 2 - std::atan2(behind[1], behind[0]);
  ELS_ASSIGN_OR_RETURN(objects, scene_node.Field("objects"));
  ELS_ASSIGN_OR_RETURN(n, objects.ArraySize());
  if (n > kMaxSceneObjects)
    return objects.Error(Format("%zu objects; a scene holds at most %zu", n, kMaxSceneObjects));
  Scene scene;
  for (size_t i = 0; i < n; ++i) {
    ELS_ASSIGN_OR_RETURN(object, ReadClevrObject(objects.At(i), turn));
    scene.Add(std::move(object));
  }
  return scene;
}

StatusOr<Scene> ImportClevrScene(const std::string& path, int index) {
  ELS_ASSIGN_OR_RETURN(text, ReadFile(path));
  return ClevrSceneFromJson(text, path, index);
}

}  // namespace els
