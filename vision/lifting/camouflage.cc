// A gray object on gray ground: its lit side may have grown into the
// ground, leaving its top (and a dark edge) as its region, which then fits
// badly. The ground that a shape's silhouette covers is that object's if
// min_lit_share of the region is brighter than the ground (of a shadow,
// none is), the shape fits it by split_gain better camouflaged, the region
// is between min_camouflage and max_camouflage of the silhouette, and the
// colour steps at its outline, where it ends on that ground or on the
// region, show a side's edge (camouflage_edge).
#include <algorithm>
#include <cmath>

#include "vision/lifting/lifter.h"

namespace els {

void Lifter::FindCamouflaged() {
  const std::vector<Eigen::Vector2d> tints = MeanTints(regions_.size());
  for (size_t k = 0; k < regions_.size(); ++k) {
    const Region& r = regions_[k];
    if (r.pixels < o_.min_region || !std::isfinite(fits_[k].miss) || fits_[k].miss < o_.split_gain ||
        tints[k].norm() >= o_.min_tint || !SeenFoot(static_cast<int>(k), r))
      continue;
    int lit = 0;  // its pixels brighter than their row's ground
    for (int v = r.v0; v <= r.v1; ++v)
      for (int u = r.u0; u <= r.u1; ++u)
        lit += label_[Index(u, v)] == static_cast<int>(k) && Brightness(rgb_, u, v) > row_brightness_[static_cast<size_t>(v)];
    if (lit < o_.min_lit_share * r.pixels) continue;
    const ShapeFit hidden = Fit(static_cast<int>(k), r, fits_[k].miss - o_.split_gain, true);
    if (!std::isfinite(hidden.miss)) continue;
    const Extent e = Silhouette(hidden.kind, hidden.centre, hidden.size);
    ConvexHull(projected_, hull_);
    const int top = static_cast<int>(std::max(0.0, e.top)), bottom = static_cast<int>(std::min(h_ - 1.0, e.bottom));
    auto ours = [&](int u, int v) { return IsGround(u, v) || label_[Index(u, v)] == static_cast<int>(k); };
    int area = 0, steps = 0, step_sum = 0;
    for (int v = top; v <= bottom; ++v) {
      const auto [a, b] = Columns(hull_, v);
      area += std::max(0, b - a + 1);
      for (const auto& [at, out] : {std::pair(a, -1), std::pair(b, 1)}) {  // the largest step near each end of ours
        if (a > b || at <= o_.edge_reach || at + o_.edge_reach + 1 >= w_ || !ours(at, v)) continue;
        int largest = 0;
        for (int d = -o_.edge_reach; d <= o_.edge_reach; ++d)
          if (ours(at + d, v) && ours(at + d + out, v)) largest = std::max(largest, Difference(rgb_, at + d, v, at + d + out, v));
        step_sum += largest, ++steps;
      }
    }
    // Or the region is the shape's top face, whole in the image, its sides
    // the very ground's colour.
    bool top_alone = false;
    const bool flat_top = hidden.kind == kLiftedCylinder || hidden.kind >= kLiftedCube;
    if (flat_top && step_sum < o_.camouflage_edge * steps && r.u0 > 0 && r.v0 > 0 && r.u1 + 1 < w_ && r.v1 + 1 < h_) {
      const Extent f = Silhouette(hidden.kind, hidden.centre, hidden.size, true);
      ConvexHull(projected_, face_hull_);
      int face = 0, in = 0;
      for (int v = static_cast<int>(std::max(0.0, f.top)); v <= static_cast<int>(std::min(h_ - 1.0, f.bottom)); ++v) {
        const auto [a, b] = Columns(face_hull_, v);
        face += std::max(0, b - a + 1);
        for (int u = a; u <= b; ++u) in += label_[Index(u, v)] == static_cast<int>(k);
      }
      top_alone = in >= o_.top_share * face && in >= o_.top_share * r.pixels;
    }
    if (r.pixels < o_.min_camouflage * area || r.pixels > o_.max_camouflage * area ||
        (step_sum < o_.camouflage_edge * steps && !top_alone) || steps == 0)
      continue;
    Region whole = r;
    for (int v = top; v <= bottom; ++v) {
      const auto [a, b] = Columns(hull_, v);
      for (int u = a; u <= b; ++u) {
        if (!IsGround(u, v)) continue;
        label_[Index(u, v)] = static_cast<int>(k);
        MakeObject(Index(u, v));
        whole.Extend(u, v);
      }
    }
    regions_[k] = whole, fits_[k] = hidden;
  }
}

}  // namespace els
