// Objects of one colour that touch in the image make one region, which one
// shape fits badly. Such a region is cut where its outline jumps (a row
// where its left or right end moves, or a column where its top or bottom
// does) or across a line where most of it steps in colour (a nearer
// object's edge), at the cut whose two parts fit best, if they miss by
// split_gain less than the whole; or along the silhouette that covers it
// best, if the part it covers alone misses by less than that and by at
// most peel_share of the whole (the rest is a farther object it hides,
// which may fit badly), unless the cut's two parts miss by split_gain less
// than the peel's two; the parts may be cut again.
#include <algorithm>
#include <cmath>
#include <optional>

#include "vision/lifting/lifter.h"

namespace els {

// Of region k within `r`, the part one silhouette covers best: the most
// region pixels less ground_cost per ground pixel (pixels of other regions
// may hide it and cost nothing). Left in `cover_hull_`; false if none gains.
bool Lifter::Cover(int k, const Region& r) {
  const int stride = r.u1 - r.u0 + 2;
  region_before_.assign(static_cast<size_t>(r.v1 - r.v0 + 1) * stride, 0);
  for (int v = r.v0; v <= r.v1; ++v)
    for (int u = r.u0; u <= r.u1; ++u) {
      const size_t i = static_cast<size_t>(v - r.v0) * stride + (u - r.u0);
      region_before_[i + 1] = region_before_[i] + (label_[Index(u, v)] == k);
    }
  double best = 0;
  int best_u = -1, best_v = -1;
  auto try_foot = [&](int u, int v) {
    const Eigen::Vector3d g = Ray(u, v);
    if (g.z() >= -1e-9) return;
    const Eigen::Vector3d foot = OnGround(g);
    for (int kind = kLiftedCylinder; kind < kinds(); kind += kind < kLiftedCube ? 1 : 2)  // cubes 15 degrees apart
      for (double size : kLiftedSizes) {
        const double tall = kind == kLiftedBowl ? size / 2 : size;
        if (TopCentreRow(foot, tall) < r.v0 - o_.cover_slack) continue;  // a cheap test first
        const Extent e = Silhouette(kind, foot, size);
        if (e.top < r.v0 - o_.cover_slack || e.left < r.u0 - o_.cover_slack || e.right > r.u1 + o_.cover_slack) continue;
        ConvexHull(projected_, hull_);
        double gain = 0;
        for (int row = static_cast<int>(std::ceil(std::clamp(e.top - 0.5, 0.0, h_ + 0.0))),
                 end = static_cast<int>(std::floor(std::clamp(e.bottom - 0.5, -1.0, h_ - 1.0)));
             row <= end; ++row) {
          const auto [a, b] = Columns(hull_, row);
          if (a > b) continue;
          const size_t g0 = static_cast<size_t>(row) * (w_ + 1);
          gain -= o_.ground_cost * (ground_before_[g0 + b + 1] - ground_before_[g0 + a]);
          const int ra = std::max(a, r.u0), rb = std::min(b, r.u1);
          if (row < r.v0 || row > r.v1 || ra > rb) continue;
          const size_t r0 = static_cast<size_t>(row - r.v0) * stride;
          gain += region_before_[r0 + rb - r.u0 + 1] - region_before_[r0 + ra - r.u0];
        }
        if (gain > best) best = gain, best_u = u, best_v = v, cover_hull_ = hull_;
      }
  };
  // Feet on a coarse grid of the region's pixels (and of the rows below it
  // down to half its height where its foot is hidden), then every pixel
  // around the best.
  const int step = std::max(1, (r.v1 - r.v0) / o_.cover_grid);
  const int lowest = r.v1 + (SeenFoot(k, r) ? step : (r.v1 - r.v0) / 2);
  for (int v = r.v0; v <= std::min(h_ - 1, lowest); v += step)
    for (int u = r.u0; u <= r.u1; u += step) try_foot(u, v);
  if (best_u < 0) return false;
  const int cu = best_u, cv = best_v;
  for (int v = std::max(0, cv - step + 1); v <= std::min(h_ - 1, cv + step - 1); ++v)
    for (int u = std::max(0, cu - step + 1); u <= std::min(w_ - 1, cu + step - 1); ++u) try_foot(u, v);
  return true;
}

// Region `from` within `whole` cut along `cover_hull_` (a nearer object: its
// pixels one part, the rest the other). The largest connected piece outside
// becomes `to`, each other piece of min_region pixels or more to + 1, to + 2, ...
// (other_pieces_); the rest stays.
void Lifter::Peel(const Region& whole, int from, int to) {
  for (int v = whole.v0; v <= whole.v1; ++v) {
    int a = w_, b = -1;  // the cover's columns within cover_margin of row v
    for (int dv = -o_.cover_margin; dv <= o_.cover_margin; ++dv) {
      const auto [a2, b2] = Columns(cover_hull_, v + dv);
      if (a2 <= b2) a = std::min(a, a2 - o_.cover_margin), b = std::max(b, b2 + o_.cover_margin);
    }
    for (int u = whole.u0; u <= whole.u1; ++u)
      if (label_[Index(u, v)] == from && (u < a || u > b)) label_[Index(u, v)] = to;
  }
  largest_piece_.clear();
  other_pieces_.clear();
  for (int v = whole.v0; v <= whole.v1; ++v)
    for (int u = whole.u0; u <= whole.u1; ++u) {
      if (label_[Index(u, v)] != to) continue;
      piece_.assign(1, static_cast<int>(Index(u, v)));
      label_[Index(u, v)] = from;
      for (size_t next = 0; next < piece_.size(); ++next) {
        const int pu = piece_[next] % w_, pv = piece_[next] / w_;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int u2 = pu + du[d], v2 = pv + dv[d];
          if (u2 < 0 || v2 < 0 || u2 >= w_ || v2 >= h_ || label_[Index(u2, v2)] != to) continue;
          label_[Index(u2, v2)] = from;
          piece_.push_back(static_cast<int>(Index(u2, v2)));
        }
      }
      if (piece_.size() > largest_piece_.size()) std::swap(piece_, largest_piece_);
      if (piece_.size() >= static_cast<size_t>(o_.min_region)) other_pieces_.push_back(std::move(piece_));
    }
  for (int i : largest_piece_) label_[static_cast<size_t>(i)] = to;
  for (size_t j = 0; j < other_pieces_.size(); ++j)
    for (int i : other_pieces_[j]) label_[static_cast<size_t>(i)] = to + 1 + static_cast<int>(j);
}

void Lifter::CutTouching() {
  ground_before_.assign(static_cast<size_t>(h_) * (w_ + 1), 0);  // row v's ground pixels left of u
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u) {
      const size_t i = static_cast<size_t>(v) * (w_ + 1) + u;
      ground_before_[i + 1] = ground_before_[i] + !object_[Index(u, v)];
    }
  std::vector<int> first(static_cast<size_t>(std::max(w_, h_))), last(first.size());
  size_t cuts_left = o_.max_regions;
  for (size_t k = 0; k < regions_.size() && cuts_left > 0; ++k) {
    if (regions_[k].pixels < 2 * o_.min_region || !std::isfinite(fits_[k].miss) || fits_[k].miss < o_.split_gain) continue;
    const Region whole = regions_[k];
    const int m = static_cast<int>(regions_.size());  // the label of the cut-off part
    struct Cut {
      bool rows;
      int at;
    };
    std::vector<std::pair<int, Cut>> jumps;  // (how far the outline jumps, the cut before it)
    std::vector<std::pair<int, Cut>> edges;  // (pixels that step in colour across it, the cut before it)
    for (bool rows : {true, false}) {
      const int lo = rows ? whole.v0 : whole.u0, hi = rows ? whole.v1 : whole.u1;
      for (int a = lo; a <= hi; ++a) {
        first[static_cast<size_t>(a)] = std::numeric_limits<int>::max();
        last[static_cast<size_t>(a)] = -1;
      }
      for (int v = whole.v0; v <= whole.v1; ++v)
        for (int u = whole.u0; u <= whole.u1; ++u) {
          if (label_[Index(u, v)] != static_cast<int>(k)) continue;
          const int a = rows ? v : u, b = rows ? u : v;
          first[static_cast<size_t>(a)] = std::min(first[static_cast<size_t>(a)], b);
          last[static_cast<size_t>(a)] = std::max(last[static_cast<size_t>(a)], b);
        }
      for (int a = lo + o_.min_part; a <= hi - o_.min_part; ++a) {
        if (last[static_cast<size_t>(a)] < 0 || last[static_cast<size_t>(a - 1)] < 0) continue;
        const int jump = std::max(std::abs(first[static_cast<size_t>(a)] - first[static_cast<size_t>(a - 1)]),
                                  std::abs(last[static_cast<size_t>(a)] - last[static_cast<size_t>(a - 1)]));
        if (jump >= o_.min_jump) jumps.push_back({jump, {rows, a}});
      }
      // Lines across which most of the region steps in colour (a nearer object's edge).
      for (int a = lo + o_.min_part; a <= hi - o_.min_part; ++a) {
        int shared = 0, steps = 0;
        for (int b = rows ? whole.u0 : whole.v0; b <= (rows ? whole.u1 : whole.v1); ++b) {
          const int u = rows ? b : a, v = rows ? a : b, u2 = rows ? u : u - 1, v2 = rows ? v - 1 : v;
          if (label_[Index(u, v)] != static_cast<int>(k) || label_[Index(u2, v2)] != static_cast<int>(k)) continue;
          ++shared;
          steps += Difference(rgb_, u, v, u2, v2) >= o_.edge_step;
        }
        if (steps >= 2 * o_.min_part && steps >= o_.edge_share * shared) edges.push_back({steps, {rows, a}});
      }
    }
    auto larger = [](const auto& x, const auto& y) { return x.first > y.first; };
    std::stable_sort(jumps.begin(), jumps.end(), larger);
    if (jumps.size() > o_.max_cuts) jumps.resize(o_.max_cuts);
    std::stable_sort(edges.begin(), edges.end(), larger);
    for (size_t i = 0; i < std::min(edges.size(), o_.max_edge_cuts); ++i) {
      const Cut& cut = edges[i].second;
      if (std::none_of(jumps.begin(), jumps.end(),
                       [&](const auto& j) { return j.second.rows == cut.rows && j.second.at == cut.at; }))
        jumps.push_back(edges[i]);
    }
    auto relabel = [&](const Cut& cut, int from, int to) {
      for (int v = whole.v0; v <= whole.v1; ++v)
        for (int u = whole.u0; u <= whole.u1; ++u)
          if (label_[Index(u, v)] == from && (cut.rows ? v : u) >= cut.at) label_[Index(u, v)] = to;
    };
    double best = fits_[k].miss - o_.split_gain;
    std::optional<Cut> chosen;
    for (const auto& [jump, cut] : jumps) {
      relabel(cut, static_cast<int>(k), m);
      const Region a = Measure(static_cast<int>(k), whole), b = Measure(m, whole);
      if (a.pixels >= o_.min_region && b.pixels >= o_.min_region) {
        const double miss_a = Fit(static_cast<int>(k), a, best).miss;
        const double miss = miss_a < best ? miss_a + Fit(m, b, best - miss_a).miss : miss_a;
        if (miss < best) best = miss, chosen = cut;
      }
      relabel({cut.rows, std::numeric_limits<int>::min()}, m, static_cast<int>(k));
    }
    // Or along the silhouette that covers it best.
    bool peeled = false;
    if (Cover(static_cast<int>(k), whole)) {
      Peel(whole, static_cast<int>(k), m);
      const Region a = Measure(static_cast<int>(k), whole), b = Measure(m, whole);
      if (a.pixels >= o_.min_region && b.pixels >= o_.min_region) {
        const double miss_a = Fit(static_cast<int>(k), a, std::min(best, o_.peel_share * fits_[k].miss)).miss;
        peeled = std::isfinite(miss_a) && (!chosen || std::isfinite(Fit(m, b, best + o_.split_gain - miss_a).miss));
      }
      if (!peeled)
        for (int j = 0; j <= static_cast<int>(other_pieces_.size()); ++j)
          relabel({true, std::numeric_limits<int>::min()}, m + j, static_cast<int>(k));
    }
    if (!peeled) {
      if (!chosen) continue;
      relabel(*chosen, static_cast<int>(k), m);
    }
    regions_[k] = Measure(static_cast<int>(k), whole);
    fits_[k] = Fit(static_cast<int>(k), regions_[k]);
    for (int j = 0; j <= (peeled ? static_cast<int>(other_pieces_.size()) : 0); ++j) {
      regions_.push_back(Measure(m + j, whole));
      cut_from_.push_back(cut_from_[k]);
      fits_.push_back(Fit(m + j, regions_.back()));
    }
    --cuts_left;
    --k;  // and try the first part again
  }
}

}  // namespace els
