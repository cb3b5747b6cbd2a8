#include "vision/ground_lifting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace els {
namespace {

constexpr double kMaxHeight = 1.5;  // no CLEVR object is taller
constexpr int kGroundColourTolerance = 28;  // from the row's median, summed over the channels (0..765)

}  // namespace

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera) {
  const int w = rgb.width, h = rgb.height;
  ImageDepth depth(w, h, 1, 0.0f);
  const Eigen::Matrix3d R = camera.X_WC.linear();
  const Eigen::Vector3d origin = camera.X_WC.translation();
  // The ray of pixel (u, v) in camera axes, scaled to unit depth.
  auto ray = [&](int u, int v) { return Eigen::Vector3d((u + 0.5 - camera.cx) / camera.fx, (v + 0.5 - camera.cy) / camera.fy, 1); };
  // Object pixels: far from their row's median colour.
  std::vector<uint8_t> object(static_cast<size_t>(w) * h, 0);
  std::vector<uint8_t> channel(static_cast<size_t>(w));
  for (int v = 0; v < h; ++v) {
    std::array<int, 3> median{};
    for (int c = 0; c < 3; ++c) {
      for (int u = 0; u < w; ++u) channel[static_cast<size_t>(u)] = rgb.at(u, v, c);
      std::nth_element(channel.begin(), channel.begin() + w / 2, channel.end());
      median[static_cast<size_t>(c)] = channel[static_cast<size_t>(w / 2)];
    }
    for (int u = 0; u < w; ++u) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(rgb.at(u, v, c) - median[static_cast<size_t>(c)]);
      object[static_cast<size_t>(v) * w + u] = d > kGroundColourTolerance;
    }
  }
  // The camera's view direction on the ground: the upright faces' normal.
  Eigen::Vector3d facing = R.col(2);
  facing.z() = 0;
  if (facing.norm() < 1e-9) return depth;  // looking straight down: no upright face is seen
  facing.normalize();
  // Where pixel (u, v)'s ray meets the ground, if it does.
  auto ground = [&](int u, int v, Eigen::Vector3d& p) {
    const Eigen::Vector3d r_W = R * ray(u, v);
    if (r_W.z() >= -1e-9) return false;
    p = origin + (-origin.z() / r_W.z()) * r_W;
    return true;
  };
  auto is_object = [&](int u, int v) { return object[static_cast<size_t>(v) * w + u] != 0; };
  for (int u = 0; u < w; ++u) {
    Eigen::Vector3d contact;
    bool have_contact = false;
    double height = 0;  // of the object standing at `contact`
    for (int v = h - 1; v >= 0; --v) {
      const Eigen::Vector3d r_W = R * ray(u, v);
      if (!is_object(u, v)) {
        have_contact = ground(u, v, contact);
        if (have_contact) depth.at(u, v) = static_cast<float>(-origin.z() / r_W.z());
        continue;
      }
      if (!have_contact) continue;
      // CLEVR's shapes are as tall as they are wide: the widest run of object
      // pixels seen so far up this column, at the contact's distance.
      if (v + 1 < h && !is_object(u, v + 1)) height = 0;
      int a = u, b = u;
      while (a > 0 && is_object(a - 1, v)) --a;
      while (b + 1 < w && is_object(b + 1, v)) ++b;
      const double distance = (contact - origin).dot(R.col(2));
      height = std::min(kMaxHeight, std::max(height, (b - a + 1) * distance / camera.fx));
      // On the upright face through the contact point, or on the top face.
      const double along = facing.dot(r_W);
      if (along <= 1e-9) continue;
      double t = facing.dot(contact - origin) / along;
      if (origin.z() + t * r_W.z() > height && r_W.z() < -1e-9) t = (height - origin.z()) / r_W.z();
      if (t > 0) depth.at(u, v) = static_cast<float>(t);
    }
  }
  return depth;
}

}  // namespace els
