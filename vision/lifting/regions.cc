// Regions: object pixels joined to neighbours of a like colour or
// chromaticity; highlights joined to the region they border most; the
// shadow a hued region took in through its soft edge given back to the ground.
#include <algorithm>
#include <numeric>

#include "vision/lifting/lifter.h"

namespace els {
namespace {

int Find(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

void Join(std::vector<int>& parent, int a, int b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
}

}  // namespace

void Lifter::MakeRegions() {
  // Faces of one object differ in brightness, not in chromaticity.
  auto alike = [&](int u, int v, int u2, int v2) {
    if (Difference(rgb_, u, v, u2, v2) <= o_.join_tolerance) return true;
    if (Brightness(rgb_, u, v) < o_.min_colour_brightness || Brightness(rgb_, u2, v2) < o_.min_colour_brightness)
      return false;  // too dark to tell a colour
    return LikeChroma(ChromaAt(rgb_, u, v), ChromaAt(rgb_, u2, v2));
  };
  std::vector<int> parent(n_);
  std::iota(parent.begin(), parent.end(), 0);
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u) {
      if (!object_[Index(u, v)]) continue;
      const int i = static_cast<int>(Index(u, v));
      if (u + 1 < w_ && object_[Index(u + 1, v)] && alike(u, v, u + 1, v)) Join(parent, i, i + 1);
      if (v + 1 < h_ && object_[Index(u, v + 1)] && alike(u, v, u, v + 1)) Join(parent, i, i + w_);
    }
  // Highlights and reflections make small regions: each joins the region it
  // borders most (smallest first, so that chains of them end in a large one).
  std::vector<int> size(n_, 0);
  std::vector<std::array<int, 4>> bounds(n_, {w_, -1, h_, -1});  // of each root's pixels: u0, u1, v0, v1
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u) {
      if (!object_[Index(u, v)]) continue;
      const size_t root = static_cast<size_t>(Find(parent, static_cast<int>(Index(u, v))));
      ++size[root];
      std::array<int, 4>& b = bounds[root];
      b = {std::min(b[0], u), std::max(b[1], u), std::min(b[2], v), std::max(b[3], v)};
    }
  std::vector<int> small;
  for (size_t i = 0; i < n_; ++i)
    if (object_[i] && parent[i] == static_cast<int>(i) && size[i] < o_.min_region) small.push_back(static_cast<int>(i));
  std::stable_sort(small.begin(), small.end(),
                   [&](int a, int b) { return size[static_cast<size_t>(a)] < size[static_cast<size_t>(b)]; });
  for (int root : small) {
    if (Find(parent, root) != root) continue;
    std::vector<std::pair<int, int>> borders;  // (neighbour root, shared edges)
    const std::array<int, 4> b = bounds[static_cast<size_t>(root)];
    for (int v = b[2]; v <= b[3]; ++v)
      for (int u = b[0]; u <= b[1]; ++u) {
        if (!object_[Index(u, v)] || Find(parent, static_cast<int>(Index(u, v))) != root) continue;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int u2 = u + du[k], v2 = v + dv[k];
          if (u2 < 0 || v2 < 0 || u2 >= w_ || v2 >= h_ || !object_[Index(u2, v2)]) continue;
          const int other = Find(parent, static_cast<int>(Index(u2, v2)));
          if (other == root) continue;
          auto it = std::find_if(borders.begin(), borders.end(), [other](const auto& b) { return b.first == other; });
          if (it == borders.end()) borders.push_back({other, 1});
          else ++it->second;
        }
      }
    if (borders.empty()) continue;
    const auto best = std::max_element(borders.begin(), borders.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    const int into = best->first;
    const int merged = size[static_cast<size_t>(root)] + size[static_cast<size_t>(into)];
    const std::array<int, 4> c = bounds[static_cast<size_t>(into)];
    Join(parent, root, into);
    const size_t joined = static_cast<size_t>(Find(parent, root));
    size[joined] = merged;
    bounds[joined] = {std::min(b[0], c[0]), std::max(b[1], c[1]), std::min(b[2], c[2]), std::max(b[3], c[3])};
  }
  label_.assign(n_, -1);
  std::vector<int> region_of_root(n_, -1);
  int region_count = 0;
  for (size_t i = 0; i < n_; ++i) {
    if (!object_[i]) continue;
    const size_t root = static_cast<size_t>(Find(parent, static_cast<int>(i)));
    if (region_of_root[root] < 0) region_of_root[root] = region_count++;
    label_[i] = region_of_root[root];
  }
  // A region of a hue that reaches the ground through pixels of the
  // ground's chromaticity took in a shadow (chained through the soft edge
  // between them): those pixels are ground, unless some are as bright as
  // the ground and they are many of the region's (a metal object mirroring
  // the ground, or a gray object merged with a hued one).
  {
    const std::vector<Eigen::Vector2d> tint = MeanTints(static_cast<size_t>(region_count));
    auto unhued = [&](int u, int v) {  // an object pixel with the ground's chromaticity, not its region's tint
      const int k = label_[Index(u, v)];
      if (k < 0) return false;
      const Eigen::Vector2d& t = tint[static_cast<size_t>(k)];
      return t.norm() >= o_.min_hue && TintAt(rgb_, u, v).dot(t) < o_.fringe_hue * t.squaredNorm() &&
             LikeChroma(ChromaAt(rgb_, u, v), row_chroma_[static_cast<size_t>(v)]);
    };
    queue_.clear();
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (int v = 0; v < h_; ++v)
      for (int u = 0; u < w_; ++u) {
        if (!unhued(u, v)) continue;
        bool ground = false;
        for (int d = 0; d < 4; ++d) {
          const int u2 = u + du[d], v2 = v + dv[d];
          ground = ground || (u2 >= 0 && v2 >= 0 && u2 < w_ && v2 < h_ && !object_[Index(u2, v2)] && depth_.at(u2, v2) > 0);
        }
        if (ground) queue_.push_back(static_cast<int>(Index(u, v)));
      }
    std::vector<uint8_t> fringe(n_, 0);
    std::vector<int> trimmed(static_cast<size_t>(region_count), 0);  // pixels of each region's fringe
    std::vector<int> lit(trimmed.size(), 0);                         // of them, as bright as the ground
    for (int i : queue_) fringe[static_cast<size_t>(i)] = 1;
    for (size_t next = 0; next < queue_.size(); ++next) {
      const int u = queue_[next] % w_, v = queue_[next] / w_;
      const int k = label_[Index(u, v)];
      ++trimmed[static_cast<size_t>(k)];
      lit[static_cast<size_t>(k)] += Brightness(rgb_, u, v) >= row_brightness_[static_cast<size_t>(v)];
      for (int d = 0; d < 4; ++d) {
        const int u2 = u + du[d], v2 = v + dv[d];
        if (u2 < 0 || v2 < 0 || u2 >= w_ || v2 >= h_ || fringe[Index(u2, v2)]) continue;
        if (label_[Index(u2, v2)] != k || !unhued(u2, v2)) continue;
        fringe[Index(u2, v2)] = 1;
        queue_.push_back(static_cast<int>(Index(u2, v2)));
      }
    }
    std::vector<int> pixels(static_cast<size_t>(region_count), 0);
    for (size_t i = 0; i < n_; ++i)
      if (label_[i] >= 0) ++pixels[static_cast<size_t>(label_[i])];
    for (int i : queue_) {
      const int k = label_[static_cast<size_t>(i)];
      const bool shadow = lit[static_cast<size_t>(k)] <= o_.max_lit * trimmed[static_cast<size_t>(k)];
      if (!shadow && trimmed[static_cast<size_t>(k)] > o_.max_fringe * pixels[static_cast<size_t>(k)]) continue;
      label_[static_cast<size_t>(i)] = -1;
      object_[static_cast<size_t>(i)] = 0;
      depth_.at(i % w_, i / w_) = static_cast<float>(GroundDepth(i % w_, i / w_));
    }
  }
  guessed_ = ImageMask(w_, h_, 1);
  guessed_.pixels = object_;
  regions_.assign(static_cast<size_t>(region_count), Region());
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u)
      if (label_[Index(u, v)] >= 0) regions_[static_cast<size_t>(label_[Index(u, v)])].Extend(u, v);
}

}  // namespace els
