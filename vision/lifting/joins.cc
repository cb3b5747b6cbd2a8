// A metal object's lit top and shaded side can differ in colour enough to be
// two regions, each fitting badly or not at all (a top alone looks like a
// sphere): two regions that share min_border edges and a hue are joined when
// one shape fits them together by split_gain better than the two alone
// (parts of one cut are not: the cut decided). Ground that no step of at
// most ground_step joins to the most of it may be an object's face of the
// ground's colour, taken for ground because the ground elsewhere in its row
// is of that colour: such a patch joins the region it borders most if that
// one then fits by split_gain better.
#include <algorithm>
#include <cmath>

#include "vision/lifting/lifter.h"

namespace els {

void Lifter::JoinParts() {
  const std::vector<Eigen::Vector2d> tint = MeanTints(regions_.size());
  std::vector<std::pair<int, int>> edges;  // between regions a < b, one per pixel edge
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u) {
      const int a = label_[Index(u, v)];
      if (a < 0) continue;
      for (const auto& [u2, v2] : {std::pair(u + 1, v), std::pair(u, v + 1)}) {
        if (u2 >= w_ || v2 >= h_) continue;
        const int b = label_[Index(u2, v2)];
        if (b < 0 || b == a) continue;
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int, int>> borders;  // regions a < b that share min_border edges
  for (size_t i = 0, j = 0; i < edges.size(); i = j) {
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i >= static_cast<size_t>(o_.min_border)) borders.push_back(edges[i]);
  }
  auto like_hue = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    if (x.norm() < o_.min_tint || y.norm() < o_.min_tint) return x.norm() < o_.min_tint && y.norm() < o_.min_tint;  // grays
    return x.dot(y) > std::cos(o_.max_hue_turn) * x.norm() * y.norm();
  };
  size_t joins_left = o_.max_regions;
  for (const auto& [a, b] : borders) {
    const size_t ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
    if (joins_left == 0) break;
    if (regions_[ia].pixels < o_.min_region || regions_[ib].pixels < o_.min_region || cut_from_[ia] == cut_from_[ib] ||
        !like_hue(tint[ia], tint[ib]))
      continue;
    --joins_left;
    Region whole = regions_[ia];
    const Region part = regions_[ib];
    whole.u0 = std::min(whole.u0, part.u0), whole.u1 = std::max(whole.u1, part.u1);
    whole.v0 = std::min(whole.v0, part.v0), whole.v1 = std::max(whole.v1, part.v1);
    piece_.clear();
    for (int v = part.v0; v <= part.v1; ++v)
      for (int u = part.u0; u <= part.u1; ++u)
        if (label_[Index(u, v)] == b) label_[Index(u, v)] = a, piece_.push_back(static_cast<int>(Index(u, v)));
    const Region joined = Measure(a, whole);
    const ShapeFit both = Fit(a, joined, fits_[ia].miss + fits_[ib].miss - o_.split_gain);
    if (std::isfinite(both.miss)) {
      regions_[ia] = joined, fits_[ia] = both;
      regions_[ib] = Region(), fits_[ib] = ShapeFit();
    } else {
      for (int i : piece_) label_[static_cast<size_t>(i)] = b;
    }
  }

  // Ground patches cut off from the rest of the ground.
  std::vector<int> patch(n_, -1), sizes;
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (size_t start = 0; start < n_; ++start) {
    if (patch[start] >= 0 || !IsGround(static_cast<int>(start % w_), static_cast<int>(start / w_))) continue;
    queue_.assign(1, static_cast<int>(start));
    patch[start] = static_cast<int>(sizes.size());
    for (size_t next = 0; next < queue_.size(); ++next) {
      const int u = queue_[next] % w_, v = queue_[next] / w_;
      for (int d = 0; d < 4; ++d) {
        const int u2 = u + du[d], v2 = v + dv[d];
        if (u2 < 0 || v2 < 0 || u2 >= w_ || v2 >= h_ || patch[Index(u2, v2)] >= 0 || !IsGround(u2, v2) ||
            Difference(rgb_, u, v, u2, v2) > o_.ground_step)
          continue;
        patch[Index(u2, v2)] = patch[start];
        queue_.push_back(static_cast<int>(Index(u2, v2)));
      }
    }
    sizes.push_back(static_cast<int>(queue_.size()));
  }
  const int most = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<std::vector<int>> members(sizes.size());
  for (size_t i = 0; i < n_; ++i)
    if (patch[i] >= 0 && patch[i] != most && sizes[static_cast<size_t>(patch[i])] >= o_.min_region / 2)
      members[static_cast<size_t>(patch[i])].push_back(static_cast<int>(i));
  std::vector<int> border(regions_.size());
  for (const std::vector<int>& pixels : members) {
    if (pixels.empty()) continue;
    std::fill(border.begin(), border.end(), 0);
    for (int i : pixels)
      for (int d = 0; d < 4; ++d) {
        const int u2 = i % w_ + du[d], v2 = i / w_ + dv[d];
        if (u2 >= 0 && v2 >= 0 && u2 < w_ && v2 < h_ && label_[Index(u2, v2)] >= 0)
          ++border[static_cast<size_t>(label_[Index(u2, v2)])];
      }
    const size_t k = static_cast<size_t>(std::max_element(border.begin(), border.end()) - border.begin());
    if (border[k] < o_.min_border || !std::isfinite(fits_[k].miss) || fits_[k].miss < o_.split_gain) continue;
    Region whole = regions_[k];
    for (int i : pixels) label_[static_cast<size_t>(i)] = static_cast<int>(k), whole.Extend(i % w_, i / w_);
    const Region joined = Measure(static_cast<int>(k), whole);
    const ShapeFit both = Fit(static_cast<int>(k), joined, fits_[k].miss - o_.split_gain);
    if (!std::isfinite(both.miss)) {
      for (int i : pixels) label_[static_cast<size_t>(i)] = -1;
      continue;
    }
    regions_[k] = joined, fits_[k] = both;
    for (int i : pixels) MakeObject(static_cast<size_t>(i));
  }
}

}  // namespace els
