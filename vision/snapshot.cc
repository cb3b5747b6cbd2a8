#include "vision/snapshot.h"

#include <algorithm>
#include <cmath>

namespace els {

namespace {

// The target under the points' bounding box's centre, and the distance at
// which a sphere about it that holds every point fits the narrower field of
// view.
Framing FramePoints(const std::vector<Eigen::Vector3d>& points, double aspect) {
  Framing framing;
  if (points.empty()) {
    framing.distance_m = 12;
    return framing;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  framing.target = {(lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, 0};
  double radius = 0;
  for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - framing.target).norm());
  const double half_fov = std::atan(0.5 / 1.09375 * std::min(1.0, 1.0 / aspect));
  framing.distance_m = std::max(2.0, radius / std::tan(half_fov));
  return framing;
}

}  // namespace

Framing FrameScene(const Scene& scene, double aspect) {
  std::vector<Eigen::Vector3d> corners;
  for (const Object& o : scene.objects())
    for (const Eigen::Vector3d& c : o.box.Corners()) corners.push_back(c);
  return FramePoints(corners, aspect);
}

Framing FrameMap(const FeatureMap& map, double aspect) {
  std::vector<Eigen::Vector3d> centres;
  const MapGrid& g = map.grid();
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x)
        if (map.occupied(map.Index(x, y, z))) centres.push_back(map.Center(x, y, z));
  return FramePoints(centres, aspect);
}

}  // namespace els
