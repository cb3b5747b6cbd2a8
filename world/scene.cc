#include "world/scene.h"

namespace els {

std::string Object::Description() const {
  std::string text;
  text.append(Name(size)).append(" ").append(Name(color)).append(" ");
  text.append(Name(material)).append(" ").append(Name(shape));
  return text;
}

Object MakeObject(Shape shape, Color color, SizeClass size, Material material, double x_m,
                  double y_m, double yaw_rad) {
  Object o{shape, color, size, material, {}};
  o.box.half_extents = HalfExtents(shape, size);
  o.box.center = {x_m, y_m, o.box.half_extents.z()};
  o.box.yaw_rad = yaw_rad;
  return o;
}

}  // namespace els
