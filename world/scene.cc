#include "world/scene.h"

#include <cmath>

#include "lang/base/format.h"

namespace els {

std::string Object::Description() const {
  std::string text;
  text.append(Name(size)).append(" ").append(Name(color)).append(" ");
  text.append(Name(material)).append(" ").append(Name(shape));
  return text;
}

std::string BoxProblem(const Box& box) {
  if (!box.center.allFinite() || !box.half_extents.allFinite() || !std::isfinite(box.yaw_rad))
    return "a number is not finite";
  if (box.center.cwiseAbs().maxCoeff() > kWorldExtentM)
    return Format("centre is %g m from the origin (at most %g)", box.center.cwiseAbs().maxCoeff(), kWorldExtentM);
  if (box.half_extents.minCoeff() <= 0) return Format("half-extent %g m is not positive", box.half_extents.minCoeff());
  if (box.half_extents.maxCoeff() > kMaxHalfExtentM)
    return Format("half-extent %g m is too large (at most %g)", box.half_extents.maxCoeff(), kMaxHalfExtentM);
  return "";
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
