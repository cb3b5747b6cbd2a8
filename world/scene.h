// Scene: the objects on the ground plane, each with CLEVR attributes and a box.
//
// A value type; copying a Scene copies its objects. Not thread-safe for
// concurrent mutation.
#pragma once

#include <string>
#include <vector>

#include "world/attributes.h"
#include "world/box.h"

namespace els {

struct Object {
  Shape shape = Shape::kCube;
  Color color = Color::kGray;
  SizeClass size = SizeClass::kSmall;
  Material material = Material::kRubber;
  Box box;

  /// "large red metal cube".
  std::string Description() const;
  bool operator==(const Object&) const = default;
};

/// An object of the given attributes resting on the ground at (x, y).
Object MakeObject(Shape shape, Color color, SizeClass size, Material material, double x_m,
                  double y_m, double yaw_rad);

/// The most objects a scene file may hold (scene load, import-clevr): the
/// pairwise commands (check, relations) stay interactive below it.
inline constexpr size_t kMaxSceneObjects = 200;
/// How far from the origin a centre may be and how large a half-extent,
/// metres: a table's world, with room; past it float maths loses the scene.
inline constexpr double kWorldExtentM = 1000, kMaxHalfExtentM = 100;

/// What is wrong with `box` as part of a scene ("centre is 1e+06 m from the
/// origin (at most 1000)"), or "" when nothing is.
std::string BoxProblem(const Box& box);

class Scene {
 public:
  Scene() = default;
  explicit Scene(std::vector<Object> objects) : objects_(std::move(objects)) {}

  const std::vector<Object>& objects() const { return objects_; }
  size_t size() const { return objects_.size(); }
  bool empty() const { return objects_.empty(); }
  const Object& object(size_t i) const { return objects_[i]; }

  void Add(Object object) { objects_.push_back(std::move(object)); }
  void SetBox(size_t i, const Box& box) { objects_[i].box = box; }

  bool operator==(const Scene&) const = default;

 private:
  std::vector<Object> objects_;
};

}  // namespace els
