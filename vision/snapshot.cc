#include "vision/snapshot.h"

#include <algorithm>
#include <cmath>

namespace els {

Framing FrameScene(const Scene& scene, double aspect) {
  Framing framing;
  if (scene.empty()) {
    framing.distance_m = 12;
    return framing;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Object& o : scene.objects()) {
    for (const Eigen::Vector3d& c : o.box.Corners()) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  }
  framing.target = {(lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, 0};
  // Radius of a sphere about the target that holds every box, then the
  // distance at which that sphere fits the narrower field of view.
  double radius = 0;
  for (const Object& o : scene.objects())
    for (const Eigen::Vector3d& c : o.box.Corners()) radius = std::max(radius, (c - framing.target).norm());
  const double half_fov = std::atan(0.5 / 1.09375 * std::min(1.0, 1.0 / aspect));
  framing.distance_m = std::max(2.0, radius / std::tan(half_fov));
  return framing;
}

}  // namespace els
