#include "vision/lifting/lifter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace els {

void ConvexHull(std::vector<Eigen::Vector2d>& p, std::vector<Eigen::Vector2d>& hull) {
  if (p.size() < 3) {
    hull = p;
    return;
  }
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  hull.assign(2 * p.size(), Eigen::Vector2d::Zero());
  size_t k = 0;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
}

void Region::Extend(int u, int v) {
  ++pixels;
  u0 = std::min(u0, u);
  u1 = std::max(u1, u);
  v0 = std::min(v0, v);
  v1 = std::max(v1, v);
}

Lifter::Lifter(const ImageRgb8& rgb, const Camera& camera, const LiftingOptions& options)
    : rgb_(rgb),
      camera_(camera),
      o_(options),
      w_(rgb.width),
      h_(rgb.height),
      n_(static_cast<size_t>(w_) * h_),
      R_(camera.X_WC.linear()),
      origin_(camera.X_WC.translation()),
      cu_(camera.cx + 0.5),
      cv_(camera.cy + 0.5),
      depth_(w_, h_, 1, 0.0f) {
  for (size_t i = 0; i < circle_.size(); ++i) {
    const double a = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(circle_.size());
    circle_[i] = {std::cos(a), std::sin(a)};
  }
}

std::vector<Eigen::Vector2d> Lifter::MeanTints(size_t regions) const {
  std::vector<Eigen::Vector2d> tint(regions, Eigen::Vector2d::Zero());
  std::vector<int> tinted(regions, 0);
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u) {
      const int k = label_[Index(u, v)];
      if (k < 0 || Brightness(rgb_, u, v) < o_.min_tint_brightness) continue;
      tint[static_cast<size_t>(k)] += TintAt(rgb_, u, v);
      ++tinted[static_cast<size_t>(k)];
    }
  for (size_t k = 0; k < regions; ++k)
    if (tinted[k] > 0) tint[k] /= tinted[k];
  return tint;
}

void Lifter::MakeObject(size_t i) {
  object_[i] = 1;
  depth_.pixels[i] = 0;
  guessed_.pixels[i] = 1;
}

Region Lifter::Measure(int k, const Region& within) const {
  Region r;
  for (int v = within.v0; v <= within.v1; ++v)
    for (int u = within.u0; u <= within.u1; ++u)
      if (label_[Index(u, v)] == k) r.Extend(u, v);
  return r;
}

std::pair<int, int> Lifter::Columns(const std::vector<Eigen::Vector2d>& polygon, int v) const {
  const auto [lo, hi] = SpanAt(polygon, 1, v + 0.5);
  if (!(lo <= hi)) return std::pair<int, int>(1, 0);
  return std::pair<int, int>(static_cast<int>(std::ceil(std::clamp(lo - 0.5, 0.0, w_ + 0.0))),
                             static_cast<int>(std::floor(std::clamp(hi - 0.5, -1.0, w_ - 1.0))));
}

}  // namespace els
