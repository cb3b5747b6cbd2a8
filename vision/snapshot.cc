#include "vision/snapshot.h"

#include <algorithm>
#include <array>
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

ImageExtent SheetExtent(int n, ImageExtent tile) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + columns - 1) / columns;
  return {tile.width * columns, tile.height * rows};
}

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

void DrawSegment(ImageRgb8& image, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, const Camera& camera,
                 const Eigen::Vector3i& rgb, int width_px) {
  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  const Eigen::Vector3d a = X_CW * a_W, b = X_CW * b_W;
  if (a.z() <= 0.05 || b.z() <= 0.05) return;
  const Eigen::Vector2d pa(camera.fx * a.x() / a.z() + camera.cx, camera.fy * a.y() / a.z() + camera.cy);
  const Eigen::Vector2d pb(camera.fx * b.x() / b.z() + camera.cx, camera.fy * b.y() / b.z() + camera.cy);
  const int steps = static_cast<int>(std::ceil((pb - pa).lpNorm<Eigen::Infinity>()));
  if (steps > 4 * (image.width + image.height)) return;  // far off the image
  const int lo = -(width_px - 1) / 2, hi = width_px / 2;
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = pa + (pb - pa) * (steps ? static_cast<double>(k) / steps : 0.0);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    for (int dy = lo; dy <= hi; ++dy)
      for (int dx = lo; dx <= hi; ++dx) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
        for (int c = 0; c < 3; ++c) image.at(u, v, c) = static_cast<uint8_t>(rgb[c]);
      }
  }
}

void DrawBox(ImageRgb8& image, const Box& box, const Camera& camera, const Eigen::Vector3i& rgb) {
  const std::array<Eigen::Vector3d, 8> corners = box.Corners();
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if ((i | bit) != i) DrawSegment(image, corners[i], corners[i | bit], camera, rgb, 2);
}

ImageRgb8 ScaledNearest(const ImageRgb8& image, int width, int height) {
  ImageRgb8 scaled(width, height, image.channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t from = (static_cast<size_t>(y) * image.height / height * image.width +
                           static_cast<size_t>(x) * image.width / width) * image.channels;
      std::copy_n(image.pixels.begin() + static_cast<std::ptrdiff_t>(from), image.channels,
                  scaled.pixels.begin() + (static_cast<std::ptrdiff_t>(y) * width + x) * image.channels);
    }
  return scaled;
}

}  // namespace els
