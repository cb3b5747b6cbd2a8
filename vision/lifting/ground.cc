// The ground: seeds near their row's median colour, grown into neighbours of
// a like colour and the row's chromaticity (soft shadows and light falling off
// stay ground) but not up a step along an edge; its depth, where each ray
// meets z = 0.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "vision/lifting/lifter.h"

namespace els {

void Lifter::FindGround() {
  object_.assign(n_, 1);
  std::vector<uint8_t> channel(static_cast<size_t>(w_));
  std::vector<double> share(static_cast<size_t>(w_));
  row_chroma_.assign(static_cast<size_t>(h_), Chroma{});
  row_brightness_.assign(static_cast<size_t>(h_), 0);
  queue_.clear();
  queue_.reserve(n_);
  for (int v = 0; v < h_; ++v) {
    std::array<int, 3> median{};
    for (int c = 0; c < 3; ++c) {
      for (int u = 0; u < w_; ++u) channel[static_cast<size_t>(u)] = rgb_.at(u, v, c);
      std::nth_element(channel.begin(), channel.begin() + w_ / 2, channel.end());
      median[static_cast<size_t>(c)] = channel[static_cast<size_t>(w_ / 2)];
    }
    row_brightness_[static_cast<size_t>(v)] = median[0] + median[1] + median[2];
    // The ground's chromaticity: the median r and g shares (a median colour
    // leans towards the objects' when the ground's brightness varies).
    for (int c = 0; c < 2; ++c) {
      for (int u = 0; u < w_; ++u) share[static_cast<size_t>(u)] = ChromaAt(rgb_, u, v)[static_cast<size_t>(c)];
      std::nth_element(share.begin(), share.begin() + w_ / 2, share.end());
      row_chroma_[static_cast<size_t>(v)][static_cast<size_t>(c)] = share[static_cast<size_t>(w_ / 2)];
    }
    for (int u = 0; u < w_; ++u) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(rgb_.at(u, v, c) - median[static_cast<size_t>(c)]);
      if (d <= o_.ground_colour_tolerance) {
        object_[Index(u, v)] = 0;
        queue_.push_back(static_cast<int>(Index(u, v)));
      }
    }
  }
  // The image's noise: the median brightness step between neighbours in a row.
  std::array<int, 766> step_counts{};
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u + 1 < w_; ++u)
      ++step_counts[static_cast<size_t>(std::abs(Brightness(rgb_, u + 1, v) - Brightness(rgb_, u, v)))];
  int noise = 0;
  for (int seen = step_counts[0]; 2 * seen < (w_ - 1) * h_; seen += step_counts[static_cast<size_t>(++noise)]) {}
  const int edge_step = o_.along_edge * (1 + noise);
  auto ground_like = [&](int u, int v, int u2, int v2) {  // (u2, v2) may join the ground pixel (u, v)
    if (Difference(rgb_, u, v, u2, v2) > o_.ground_step) return false;
    const int brightness = Brightness(rgb_, u2, v2);
    // A step up in brightness that runs along an edge (the pixels to either
    // side of it differ, beside it and a pixel before and after) is onto a
    // blend of the ground and a brighter face: the ground would climb such
    // blends into the face a little at a time.
    if (brightness > Brightness(rgb_, u, v)) {
      const int du = u2 - u, dv = v2 - v;  // the step; (dv, du) is its side
      int across = 0, lines = 0;
      for (int t = -1; t <= 1; ++t) {
        const int ua = u2 + dv + t * du, va = v2 + du + t * dv, ub = u2 - dv + t * du, vb = v2 - du + t * dv;
        if (std::min({ua, va, ub, vb}) < 0 || std::max(ua, ub) >= w_ || std::max(va, vb) >= h_) continue;
        across += Brightness(rgb_, ua, va) - Brightness(rgb_, ub, vb);
        ++lines;
      }
      if (lines > 0 && std::abs(across) > edge_step * lines) return false;
    }
    if (brightness < o_.min_colour_brightness) return true;  // too dark to tell a colour
    return LikeChroma(ChromaAt(rgb_, u2, v2), row_chroma_[static_cast<size_t>(v2)]);
  };
  for (size_t next = 0; next < queue_.size(); ++next) {
    const int u = queue_[next] % w_, v = queue_[next] / w_;
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int u2 = u + du[k], v2 = v + dv[k];
      if (u2 < 0 || v2 < 0 || u2 >= w_ || v2 >= h_ || !object_[Index(u2, v2)] || !ground_like(u, v, u2, v2)) continue;
      object_[Index(u2, v2)] = 0;
      queue_.push_back(static_cast<int>(Index(u2, v2)));
    }
  }
  for (int v = 0; v < h_; ++v)
    for (int u = 0; u < w_; ++u)
      if (!object_[Index(u, v)]) depth_.at(u, v) = static_cast<float>(GroundDepth(u, v));
}

}  // namespace els
