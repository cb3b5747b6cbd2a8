#include "vision/ground_lifting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

namespace els {
namespace {

constexpr double kSizes[] = {0.7, 1.4};     // CLEVR's two widths (and heights; a bowl's is half)
constexpr int kGroundColourTolerance = 6;   // from the row's median, summed over the channels (0..765)
constexpr int kGroundStep = 9;              // the ground grows into neighbours at most this different (0..765)
constexpr int kAlongEdge = 16;              // brightness step across a step up that marks it as along an edge
                                            // (0..765; times 1 + the image's median neighbour step, its noise)
constexpr int kJoinTolerance = 36;          // neighbours of one region differ by at most this (0..765)
constexpr double kChromaTolerance = 0.05;   // or their r, g shares of r + g + b differ by at most this
constexpr double kWidthWeight = 0.5;        // of a pixel of width misfit, against one of the top or bottom row
constexpr double kShiftWeight = 0.5;        // of a pixel a silhouette's middle sits off the region's, likewise
constexpr int kCubeYaws = 12;               // a cube's turns from the line of sight tried, over a quarter turn
constexpr double kHiddenExcess = 0.25;      // of a pixel a silhouette is wider than a region hidden at its side
constexpr double kHiddenSide = 0.2;         // share of a region's rows that end at another region: hidden there
constexpr int kMinRegion = 40;              // pixels; smaller regions join the neighbour they border most
constexpr double kSplitGain = 2;           // image rows and columns of fit misses a cut must save
constexpr int kMinBorder = 4;               // edges two regions share, at least, to be joined
constexpr double kMinTint = 0.03;           // a region's mean chromaticity this far from gray has a hue
constexpr double kMinHue = 0.06;            // a region's tint this far from gray: shadows it took in are trimmed
constexpr double kFringeHue = 0.3;          // a pixel with less of its region's tint than this share is without it
constexpr double kMaxFringe = 0.15;         // of a region's pixels its trimmed fringe may be, unless it is a shadow
constexpr double kMaxLit = 0.02;            // of them as bright as the ground, at most, for a shadow of any share
constexpr double kMaxHueTurn = 0.5;         // radians between two regions' hues, at most, to be joined
constexpr int kMinJump = 4;                 // pixels an outline must jump by to be cut there
constexpr int kMinPart = 4;                 // rows or columns a cut leaves on either side
constexpr size_t kMaxCuts = 4;              // the largest jumps tried
constexpr int kEdgeStep = 30;               // colour step (0..765) across a line that marks an edge there
constexpr double kEdgeShare = 0.6;          // of a line's pixels that step so, at least, to be cut there
constexpr size_t kMaxEdgeCuts = 2;          // the longest such lines tried
constexpr double kGroundCost = 3;          // region pixels a cover must gain for each ground pixel it takes
constexpr double kPeelShare = 0.5;          // of the whole's miss the part a silhouette covers may miss, at most
constexpr int kCoverMargin = 2;             // pixels around a cover that are its (its rim)
constexpr int kCoverSlack = 3;              // pixels a cover may reach past its region's top, left and right
constexpr size_t kMaxRegions = 32;          // regions fitted, cuts made, and joins tried, at most
constexpr double kBowlCost = 0.75;          // added to a bowl's fit miss (from above its outline is nearly a sphere's)
constexpr double kTieMargin = 1;            // fit misses this close between a cube and a cylinder: shading decides
constexpr double kMaxShadingSight = 30;     // degrees below the horizon the region is seen from, at most, for shading to decide
constexpr double kCurvedShare = 0.12;       // of a side's brightness variance two flat faces leave: a cylinder's
constexpr int kFootColumns = 3;             // columns a foot is tried below when one side may be hidden
constexpr int kOutlineColumns = 8;          // of the middle half, about, whose outline places the top and foot
constexpr double kMinCamouflage = 0.05;     // of a camouflaged shape's silhouette its region is, at least
constexpr double kMaxCamouflage = 0.8;      // and at most (else little of it is hidden)
constexpr double kMinLitShare = 0.5;        // of a camouflaged region's pixels brighter than the ground, at least (a shadow's: none)
constexpr double kCamouflageEdge = 12;      // mean colour step (0..765) across the outline of the ground it takes, at least
constexpr double kTopShare = 0.75;          // of a top face and of the region, at least, both hold: it is the top
constexpr int kEdgeReach = 3;               // pixels either way of that outline where its step is looked for
constexpr double kScoreMiss = 10;           // fit miss (rows and columns) that halves a solid's score
constexpr double kScorePixels = 100;        // region pixels that halve it likewise (small regions are often not objects)
constexpr int kMaxLiftWidth = 480;          // pixels; a wider image is subsampled by a whole factor first
constexpr double kMinShading = 5;           // brightness spread (0..765) across a side below which shading tells nothing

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

// The convex hull of `p` (Andrew's monotone chain), counter-clockwise; `p` is reordered.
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

// Where a convex polygon crosses the line on which coordinate `axis` (0: the
// image column, 1: the row) is `at`: the other coordinate's [lo, hi], empty if lo > hi.
std::pair<double, double> SpanAt(const std::vector<Eigen::Vector2d>& hull, int axis, double at) {
  const int other = 1 - axis;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if ((a[axis] - at) * (b[axis] - at) > 0 || a[axis] == b[axis]) continue;
    const double x = a[other] + (b[other] - a[other]) * (at - a[axis]) / (b[axis] - a[axis]);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

// The brightness at (u, v): r + g + b (0..765).
int Brightness(const ImageRgb8& rgb, int u, int v) { return rgb.at(u, v, 0) + rgb.at(u, v, 1) + rgb.at(u, v, 2); }

// How far apart the colours at (u, v) and (u2, v2) are, summed over the channels (0..765).
int Difference(const ImageRgb8& rgb, int u, int v, int u2, int v2) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d += std::abs(rgb.at(u, v, c) - rgb.at(u2, v2, c));
  return d;
}

// The chromaticity at (u, v): the r and g shares of r + g + b.
using Chroma = std::array<double, 2>;
Chroma ChromaAt(const ImageRgb8& rgb, int u, int v) {
  const int sum = Brightness(rgb, u, v);
  if (sum == 0) return {1.0 / 3, 1.0 / 3};
  return {rgb.at(u, v, 0) / static_cast<double>(sum), rgb.at(u, v, 1) / static_cast<double>(sum)};
}

// The chromaticity at (u, v) less gray's.
Eigen::Vector2d TintAt(const ImageRgb8& rgb, int u, int v) {
  const Chroma c = ChromaAt(rgb, u, v);
  return {c[0] - 1.0 / 3, c[1] - 1.0 / 3};
}

bool LikeChroma(const Chroma& a, const Chroma& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) <= kChromaTolerance;
}

struct Region {
  int pixels = 0;
  int u0 = std::numeric_limits<int>::max(), u1 = -1, v0 = std::numeric_limits<int>::max(), v1 = -1;
};

}  // namespace

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera, ImageMask* guessed, std::vector<Solid>* solids) {
  const int w = rgb.width, h = rgb.height;
  const size_t n = static_cast<size_t>(w) * h;
  ImageDepth depth(w, h, 1, 0.0f);
  if (solids != nullptr) solids->clear();
  const Eigen::Matrix3d R = camera.X_WC.linear();
  const Eigen::Vector3d origin = camera.X_WC.translation();
  // Image coordinates here are edges': pixel (u, v) covers [u, u + 1) x [v, v + 1).
  // K's are OpenCV's (a pixel's centre at its whole coordinates), so they are half a pixel less.
  const double cu = camera.cx + 0.5, cv = camera.cy + 0.5;
  // The ray of pixel (u, v) in world axes, scaled to unit depth along the optical axis.
  auto ray = [&](double u, double v) {
    return Eigen::Vector3d(R * Eigen::Vector3d((u + 0.5 - cu) / camera.fx, (v + 0.5 - cv) / camera.fy, 1));
  };
  // Where a ray going down (d.z() < 0) meets the ground.
  auto on_ground = [&](const Eigen::Vector3d& d) { return Eigen::Vector3d(origin + (-origin.z() / d.z()) * d); };
  auto index = [w](int u, int v) { return static_cast<size_t>(v) * w + u; };
  // Ground seeds: pixels near their row's median colour. The ground then
  // grows into neighbours of a like colour and the row's chromaticity, so
  // that soft shadows and light falling off across it stay ground.
  std::vector<uint8_t> object(n, 1);
  std::vector<uint8_t> channel(static_cast<size_t>(w));
  std::vector<double> share(static_cast<size_t>(w));
  std::vector<Chroma> row_chroma(static_cast<size_t>(h));
  std::vector<int> row_brightness(static_cast<size_t>(h));  // the sum of the median colour's channels
  std::vector<int> queue;
  queue.reserve(n);
  for (int v = 0; v < h; ++v) {
    std::array<int, 3> median{};
    for (int c = 0; c < 3; ++c) {
      for (int u = 0; u < w; ++u) channel[static_cast<size_t>(u)] = rgb.at(u, v, c);
      std::nth_element(channel.begin(), channel.begin() + w / 2, channel.end());
      median[static_cast<size_t>(c)] = channel[static_cast<size_t>(w / 2)];
    }
    row_brightness[static_cast<size_t>(v)] = median[0] + median[1] + median[2];
    // The ground's chromaticity: the median r and g shares (a median colour
    // leans towards the objects' when the ground's brightness varies).
    for (int c = 0; c < 2; ++c) {
      for (int u = 0; u < w; ++u) share[static_cast<size_t>(u)] = ChromaAt(rgb, u, v)[static_cast<size_t>(c)];
      std::nth_element(share.begin(), share.begin() + w / 2, share.end());
      row_chroma[static_cast<size_t>(v)][static_cast<size_t>(c)] = share[static_cast<size_t>(w / 2)];
    }
    for (int u = 0; u < w; ++u) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(rgb.at(u, v, c) - median[static_cast<size_t>(c)]);
      if (d <= kGroundColourTolerance) {
        object[index(u, v)] = 0;
        queue.push_back(static_cast<int>(index(u, v)));
      }
    }
  }
  // The image's noise: the median brightness step between neighbours in a row.
  std::array<int, 766> step_counts{};
  for (int v = 0; v < h; ++v)
    for (int u = 0; u + 1 < w; ++u) ++step_counts[static_cast<size_t>(std::abs(Brightness(rgb, u + 1, v) - Brightness(rgb, u, v)))];
  int noise = 0;
  for (int seen = step_counts[0]; 2 * seen < (w - 1) * h; seen += step_counts[static_cast<size_t>(++noise)]) {}
  const int edge_step = kAlongEdge * (1 + noise);
  auto ground_like = [&](int u, int v, int u2, int v2) {  // (u2, v2) may join the ground pixel (u, v)
    if (Difference(rgb, u, v, u2, v2) > kGroundStep) return false;
    const int brightness = Brightness(rgb, u2, v2);
    // A step up in brightness that runs along an edge (the pixels to either
    // side of it differ, beside it and a pixel before and after) is onto a
    // blend of the ground and a brighter face: the ground would climb such
    // blends into the face a little at a time.
    if (brightness > Brightness(rgb, u, v)) {
      const int du = u2 - u, dv = v2 - v;  // the step; (dv, du) is its side
      int across = 0, lines = 0;
      for (int t = -1; t <= 1; ++t) {
        const int ua = u2 + dv + t * du, va = v2 + du + t * dv, ub = u2 - dv + t * du, vb = v2 - du + t * dv;
        if (std::min({ua, va, ub, vb}) < 0 || std::max(ua, ub) >= w || std::max(va, vb) >= h) continue;
        across += Brightness(rgb, ua, va) - Brightness(rgb, ub, vb);
        ++lines;
      }
      if (lines > 0 && std::abs(across) > edge_step * lines) return false;
    }
    if (brightness < 30) return true;  // too dark to tell a colour
    return LikeChroma(ChromaAt(rgb, u2, v2), row_chroma[static_cast<size_t>(v2)]);
  };
  for (size_t next = 0; next < queue.size(); ++next) {
    const int u = queue[next] % w, v = queue[next] / w;
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int u2 = u + du[k], v2 = v + dv[k];
      if (u2 < 0 || v2 < 0 || u2 >= w || v2 >= h || !object[index(u2, v2)] || !ground_like(u, v, u2, v2)) continue;
      object[index(u2, v2)] = 0;
      queue.push_back(static_cast<int>(index(u2, v2)));
    }
  }
  // The ground: where each ray meets z = 0.
  auto ground_depth = [&](int u, int v) {
    const Eigen::Vector3d r = ray(u, v);
    return r.z() < -1e-9 ? -origin.z() / r.z() : 0.0;
  };
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (!object[index(u, v)]) depth.at(u, v) = static_cast<float>(ground_depth(u, v));

  // Regions: object pixels joined to neighbours of a like colour, or of a
  // like chromaticity (the faces of one object differ in brightness).
  auto alike = [&](int u, int v, int u2, int v2) {
    if (Difference(rgb, u, v, u2, v2) <= kJoinTolerance) return true;
    if (Brightness(rgb, u, v) < 30 || Brightness(rgb, u2, v2) < 30) return false;  // too dark to tell a colour
    return LikeChroma(ChromaAt(rgb, u, v), ChromaAt(rgb, u2, v2));
  };
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!object[index(u, v)]) continue;
      const int i = static_cast<int>(index(u, v));
      if (u + 1 < w && object[index(u + 1, v)] && alike(u, v, u + 1, v)) Join(parent, i, i + 1);
      if (v + 1 < h && object[index(u, v + 1)] && alike(u, v, u, v + 1)) Join(parent, i, i + w);
    }
  // Highlights and reflections make small regions: each joins the region it
  // borders most (smallest first, so that chains of them end in a large one).
  std::vector<int> size(n, 0);
  std::vector<std::array<int, 4>> bounds(n, {w, -1, h, -1});  // of each root's pixels: u0, u1, v0, v1
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!object[index(u, v)]) continue;
      const size_t root = static_cast<size_t>(Find(parent, static_cast<int>(index(u, v))));
      ++size[root];
      std::array<int, 4>& b = bounds[root];
      b = {std::min(b[0], u), std::max(b[1], u), std::min(b[2], v), std::max(b[3], v)};
    }
  std::vector<int> small;
  for (size_t i = 0; i < n; ++i)
    if (object[i] && parent[i] == static_cast<int>(i) && size[i] < kMinRegion) small.push_back(static_cast<int>(i));
  std::stable_sort(small.begin(), small.end(), [&](int a, int b) { return size[static_cast<size_t>(a)] < size[static_cast<size_t>(b)]; });
  for (int root : small) {
    if (Find(parent, root) != root) continue;
    std::vector<std::pair<int, int>> borders;  // (neighbour root, shared edges)
    const std::array<int, 4> b = bounds[static_cast<size_t>(root)];
    for (int v = b[2]; v <= b[3]; ++v)
      for (int u = b[0]; u <= b[1]; ++u) {
        if (!object[index(u, v)] || Find(parent, static_cast<int>(index(u, v))) != root) continue;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int u2 = u + du[k], v2 = v + dv[k];
          if (u2 < 0 || v2 < 0 || u2 >= w || v2 >= h || !object[index(u2, v2)]) continue;
          const int other = Find(parent, static_cast<int>(index(u2, v2)));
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
  std::vector<int> label(n, -1);
  std::vector<int> region_of_root(n, -1);
  int region_count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!object[i]) continue;
    const size_t root = static_cast<size_t>(Find(parent, static_cast<int>(i)));
    if (region_of_root[root] < 0) region_of_root[root] = region_count++;
    label[i] = region_of_root[root];
  }
  // Each region's mean tint, over its pixels bright enough to tell a colour.
  auto mean_tints = [&](size_t regions) {
    std::vector<Eigen::Vector2d> tint(regions, Eigen::Vector2d::Zero());
    std::vector<int> tinted(regions, 0);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const int k = label[index(u, v)];
        if (k < 0 || Brightness(rgb, u, v) < 60) continue;
        tint[static_cast<size_t>(k)] += TintAt(rgb, u, v);
        ++tinted[static_cast<size_t>(k)];
      }
    for (size_t k = 0; k < regions; ++k)
      if (tinted[k] > 0) tint[k] /= tinted[k];
    return tint;
  };
  // A region of a hue that reaches the ground through pixels of the
  // ground's chromaticity took in a shadow (chained through the soft edge
  // between them): those pixels are ground, unless some are as bright as
  // the ground and they are many of the region's (a metal object mirroring
  // the ground, or a gray object merged with a hued one).
  {
    const std::vector<Eigen::Vector2d> tint = mean_tints(static_cast<size_t>(region_count));
    auto unhued = [&](int u, int v) {  // an object pixel with the ground's chromaticity, not its region's tint
      const int k = label[index(u, v)];
      if (k < 0) return false;
      const Eigen::Vector2d& t = tint[static_cast<size_t>(k)];
      return t.norm() >= kMinHue && TintAt(rgb, u, v).dot(t) < kFringeHue * t.squaredNorm() &&
             LikeChroma(ChromaAt(rgb, u, v), row_chroma[static_cast<size_t>(v)]);
    };
    queue.clear();
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        if (!unhued(u, v)) continue;
        bool ground = false;
        for (int d = 0; d < 4; ++d) {
          const int u2 = u + du[d], v2 = v + dv[d];
          ground = ground || (u2 >= 0 && v2 >= 0 && u2 < w && v2 < h && !object[index(u2, v2)] && depth.at(u2, v2) > 0);
        }
        if (ground) queue.push_back(static_cast<int>(index(u, v)));
      }
    std::vector<uint8_t> fringe(n, 0);
    std::vector<int> trimmed(static_cast<size_t>(region_count), 0);  // pixels of each region's fringe
    std::vector<int> lit(trimmed.size(), 0);                         // of them, as bright as the ground
    for (int i : queue) fringe[static_cast<size_t>(i)] = 1;
    for (size_t next = 0; next < queue.size(); ++next) {
      const int u = queue[next] % w, v = queue[next] / w;
      const int k = label[index(u, v)];
      ++trimmed[static_cast<size_t>(k)];
      lit[static_cast<size_t>(k)] += Brightness(rgb, u, v) >= row_brightness[static_cast<size_t>(v)];
      for (int d = 0; d < 4; ++d) {
        const int u2 = u + du[d], v2 = v + dv[d];
        if (u2 < 0 || v2 < 0 || u2 >= w || v2 >= h || fringe[index(u2, v2)]) continue;
        if (label[index(u2, v2)] != k || !unhued(u2, v2)) continue;
        fringe[index(u2, v2)] = 1;
        queue.push_back(static_cast<int>(index(u2, v2)));
      }
    }
    std::vector<int> pixels(static_cast<size_t>(region_count), 0);
    for (size_t i = 0; i < n; ++i)
      if (label[i] >= 0) ++pixels[static_cast<size_t>(label[i])];
    for (int i : queue) {
      const int k = label[static_cast<size_t>(i)];
      const bool shadow = lit[static_cast<size_t>(k)] <= kMaxLit * trimmed[static_cast<size_t>(k)];
      if (!shadow && trimmed[static_cast<size_t>(k)] > kMaxFringe * pixels[static_cast<size_t>(k)]) continue;
      label[static_cast<size_t>(i)] = -1;
      object[static_cast<size_t>(i)] = 0;
      depth.at(i % w, i / w) = static_cast<float>(ground_depth(i % w, i / w));
    }
  }
  if (guessed != nullptr) {
    *guessed = ImageMask(w, h, 1);
    guessed->pixels = object;
  }
  // Ground pixel i is an object's now (the caller sets its label): a depth only where the shape's surface is.
  auto make_object = [&](size_t i) {
    object[i] = 1;
    depth.pixels[i] = 0;
    if (guessed != nullptr) guessed->pixels[i] = 1;
  };
  auto extend = [&](Region& r, int u, int v) {
    ++r.pixels;
    r.u0 = std::min(r.u0, u);
    r.u1 = std::max(r.u1, u);
    r.v0 = std::min(r.v0, v);
    r.v1 = std::max(r.v1, v);
  };
  std::vector<Region> regions(static_cast<size_t>(region_count));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (label[index(u, v)] >= 0) extend(regions[static_cast<size_t>(label[index(u, v)])], u, v);
  // Region k again, within the rows and columns of `within`.
  auto measure = [&](int k, const Region& within) {
    Region r;
    for (int v = within.v0; v <= within.v1; ++v)
      for (int u = within.u0; u <= within.u1; ++u)
        if (label[index(u, v)] == k) extend(r, u, v);
    return r;
  };

  // Each region is one object standing on the ground (see the header): the
  // shape kind and foot whose silhouette fits the region best.
  struct Extent {
    double top, bottom, left, right;  // image rows and columns
  };
  enum Kind { kCylinder, kSphere, kBowl, kCube, kKinds = kCube + kCubeYaws };  // kCube + i: a cube turned i steps
  auto height = [](int kind, double size) { return kind == kBowl ? size / 2 : size; };
  auto flat_top = [](int kind) { return kind == kCylinder || kind >= kCube; };
  // A cube's yaw: the line of sight to its foot, turned (the line's angle
  // kept for the last foot: the fits try every turn at each).
  Eigen::Vector2d sight_foot(std::numeric_limits<double>::quiet_NaN(), 0);
  double sight = 0;
  auto cube_yaw = [&](int kind, const Eigen::Vector3d& foot) {
    if (foot.head<2>() != sight_foot) sight_foot = foot.head<2>(), sight = std::atan2(foot.y() - origin.y(), foot.x() - origin.x());
    return sight + (kind - kCube) * std::numbers::pi / (2 * kCubeYaws);
  };
  // The image extent of the silhouette of a shape of width `size` (a cube's
  // side) standing at `foot` (`top_only`: of a cube's or cylinder's top face);
  // its projected points are left in `projected`.
  std::vector<Eigen::Vector2d> projected, hull;
  constexpr int kSamples = 16;  // around a circle
  std::array<Eigen::Vector2d, kSamples> circle;
  for (int i = 0; i < kSamples; ++i) {
    const double a = 2 * std::numbers::pi * i / kSamples;
    circle[static_cast<size_t>(i)] = {std::cos(a), std::sin(a)};
  }
  auto silhouette = [&](int kind, const Eigen::Vector3d& foot, double size, bool top_only = false) {
    projected.clear();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Extent e{kInf, -kInf, kInf, -kInf};
    auto add = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d c = R.transpose() * (p - origin);
      if (c.z() <= 1e-9) return;
      const double u = camera.fx * c.x() / c.z() + cu, v = camera.fy * c.y() / c.z() + cv;
      projected.emplace_back(u, v);
      e.top = std::min(e.top, v);
      e.bottom = std::max(e.bottom, v);
      e.left = std::min(e.left, u);
      e.right = std::max(e.right, u);
    };
    const double radius = size / 2;
    if (kind == kSphere || kind == kBowl) {
      // The circle where the lines of sight touch the sphere (a bowl's: below
      // its rim, a sphere's about its centre), and the sphere's top or the rim.
      const Eigen::Vector3d centre = foot + Eigen::Vector3d(0, 0, radius), to_eye = origin - centre;
      const double share = radius * radius / to_eye.squaredNorm();
      if (share >= 1) return e;
      const double rim = radius * std::sqrt(1 - share);
      const Eigen::Vector3d middle = centre + share * to_eye, a = rim * to_eye.unitOrthogonal(),
                            b = to_eye.normalized().cross(a);
      for (const Eigen::Vector2d& c : circle) {
        const Eigen::Vector3d p = middle + c.x() * a + c.y() * b;
        if (kind == kSphere || p.z() <= centre.z()) add(p);
        if (kind == kBowl) add(centre + Eigen::Vector3d(radius * c.x(), radius * c.y(), 0));
      }
      if (kind == kSphere) add(foot + Eigen::Vector3d(0, 0, size));
      return e;
    }
    if (kind >= kCube) {
      const double yaw = cube_yaw(kind, foot), c = std::cos(yaw), s = std::sin(yaw);
      for (int i = top_only ? 4 : 0; i < 8; ++i) {
        const double x = (i & 1 ? 1 : -1) * radius, y = (i & 2 ? 1 : -1) * radius;
        add(foot + Eigen::Vector3d(c * x - s * y, s * x + c * y, i & 4 ? size : 0));
      }
      return e;
    }
    for (const Eigen::Vector2d& c : circle) {  // a cylinder: its two rims
      const Eigen::Vector3d ring(radius * c.x(), radius * c.y(), 0);
      if (!top_only) add(foot + ring);
      add(foot + ring + Eigen::Vector3d(0, 0, size));
    }
    return e;
  };
  // The image row of the centre of the top of a shape of height `size` standing at
  // `foot` (-infinity behind the camera): its silhouette's top is no lower.
  auto top_centre_row = [&](const Eigen::Vector3d& foot, double size) {
    const Eigen::Vector3d top = R.transpose() * (foot + Eigen::Vector3d(0, 0, size) - origin);
    return top.z() <= 1e-9 ? -std::numeric_limits<double>::infinity() : camera.fy * top.y() / top.z() + cv;
  };
  struct Fit {
    double miss = std::numeric_limits<double>::infinity();  // image rows and columns
    int kind = kCylinder;
    double size = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  };
  std::vector<int> row_width(static_cast<size_t>(h)), row_first(static_cast<size_t>(h)), row_last(static_cast<size_t>(h));
  std::vector<uint8_t> first_hidden(static_cast<size_t>(h)), last_hidden(static_cast<size_t>(h));
  std::vector<double> profile;
  std::vector<std::array<int, 3>> columns_seen;  // (u, top or -1, bottom or -1)
  // Whether region k's side is shaded like a cylinder's (brightness varying
  // smoothly across it) rather than a cube's (one or two flat faces): of the
  // columns' mean brightness between 40% and 90% of its height, the share of
  // the variance that the best two flat pieces leave. -1: too even to tell.
  auto shaded_round = [&](int k, const Region& r) {
    profile.clear();
    const int top = r.v0 + static_cast<int>(0.4 * (r.v1 - r.v0)), bottom = r.v0 + static_cast<int>(0.9 * (r.v1 - r.v0));
    for (int u = r.u0; u <= r.u1; ++u) {
      int sum = 0, count = 0;
      for (int v = top; v <= bottom; ++v)
        if (label[index(u, v)] == k) sum += Brightness(rgb, u, v), ++count;
      if (count >= 3) profile.push_back(static_cast<double>(sum) / count);
    }
    if (profile.size() < 6) return -1;
    const size_t m = profile.size() - 2;  // without the first and last column (half outline)
    double total = 0, square = 0;
    for (size_t i = 1; i <= m; ++i) total += profile[i], square += profile[i] * profile[i];
    const double variance = square - total * total / m;
    if (variance < kMinShading * kMinShading * m) return -1;
    double left = 0, left_square = 0, best = variance;
    for (size_t i = 1; i < m; ++i) {  // the first i columns one face, the rest the other
      left += profile[i], left_square += profile[i] * profile[i];
      const double right = total - left, right_square = square - left_square;
      best = std::min(best, left_square - left * left / i + right_square - right * right / (m - i));
    }
    return best >= kCurvedShare * variance ? 1 : 0;
  };
  auto lowest = [&](int k, const Region& r, int u) {  // region k's lowest row in column u, or r.v0 - 1
    int low = r.v1;
    while (low >= r.v0 && label[index(u, low)] != k) --low;
    return low;
  };
  auto ground = [&](int u, int v) { return label[index(u, v)] < 0 && depth.at(u, v) > 0; };  // no depth: no ground seen
  auto ground_below = [&](int u, int v) { return v + 1 < h && ground(u, v + 1); };
  // Whether region k's foot is seen: ground lies right below its lowest rows
  // and below more of its columns' lowest pixels than other regions do (a
  // pixel of ground may show between a nearer object and one it hides).
  auto seen_foot = [&](int k, const Region& r) {
    int ground = 0, other = 0;
    bool contact = false;
    for (int u = r.u0; u <= r.u1; ++u) {
      const int low = lowest(k, r, u);
      if (low < r.v0 || low + 1 >= h) continue;
      if (label[index(u, low + 1)] >= 0) {
        ++other;
      } else if (ground_below(u, low)) {
        ++ground;
        contact = contact || low >= r.v1 - 2;
      }
    }
    return contact && ground > other;
  };
  // The best fit of region k missing by less than `limit` (else a miss of infinity).
  // Camouflaged: the ground may hide its foot and its rows' ends (it took a side of its colour).
  auto fit = [&](int k, const Region& r, double limit = std::numeric_limits<double>::infinity(), bool camouflaged = false) {
    Fit best, cylinder, cube;  // the best of all, of cylinders, of cubes
    best.miss = cylinder.miss = cube.miss = limit;
    // Each row's width; and, as a nearer object may hide a side (then the
    // silhouette may be wider than the region), the rows whose left or right
    // end borders another region.
    int side_blocked = 0, firsts = 0, lasts = 0;  // rows hidden at either end, at the first, at the last
    for (int v = r.v0; v <= r.v1; ++v) {
      int count = 0, a = -1, b = -1;
      for (int u = r.u0; u <= r.u1; ++u)
        if (label[index(u, v)] == k) {
          ++count;
          if (a < 0) a = u;
          b = u;
        }
      row_width[static_cast<size_t>(v)] = count;
      row_first[static_cast<size_t>(v)] = a;
      row_last[static_cast<size_t>(v)] = b;
      if (count == 0) continue;
      auto other = [&](int u) {
        if (u < 0 || u >= w) return false;
        return label[index(u, v)] >= 0 ? label[index(u, v)] != k : camouflaged && ground(u, v);
      };
      first_hidden[static_cast<size_t>(v)] = other(a - 1);
      last_hidden[static_cast<size_t>(v)] = other(b + 1);
      side_blocked += first_hidden[static_cast<size_t>(v)] || last_hidden[static_cast<size_t>(v)];
      firsts += first_hidden[static_cast<size_t>(v)];
      lasts += last_hidden[static_cast<size_t>(v)];
    }
    const bool foot_seen = !camouflaged && seen_foot(k, r);
    // About kOutlineColumns of the middle half's columns: their top pixel
    // where no region lies above it, their bottom pixel where ground lies
    // below it (-1: not seen).
    columns_seen.clear();
    const int stride = std::max(1, (r.u1 - r.u0) / 2 / kOutlineColumns);
    for (int u = r.u0 + (r.u1 - r.u0) / 4; u <= r.u1 - (r.u1 - r.u0) / 4; u += stride) {
      int top = r.v0;
      while (top <= r.v1 && label[index(u, top)] != k) ++top;
      if (top > r.v1) continue;
      const int low = lowest(k, r, u);
      const bool top_seen = top == 0 || label[index(u, top - 1)] < 0;
      columns_seen.push_back({u, top_seen ? top : -1, ground_below(u, low) ? low : -1});
    }
    const double hidden_rows = kHiddenSide * (r.v1 - r.v0 + 1);
    const bool side_hidden = side_blocked > hidden_rows;
    const bool first_side = firsts > hidden_rows, last_side = lasts > hidden_rows;
    // When one side only may be hidden, the middle may lie behind it: feet
    // are also tried below columns towards it, as far as half the region's
    // height (about a shape's width) from its other end.
    const int toward = last_side && !first_side ? 1 : first_side && !last_side ? -1 : 0;
    const double reach = toward != 0 ? std::max(0.0, 0.5 * (r.v1 - r.v0 + 1) - 0.5 * (r.u1 - r.u0 + 1)) : 0;
    const int columns = reach >= 1 ? kFootColumns : 1;
    // A bowl is fitted where its foot is seen and its outline is, but for one side.
    const bool bowls = foot_seen && (!side_hidden || toward != 0);
    // A bowl is twice as wide as it is tall: its feet are tried further on, as far
    // as the region's height from its other end (bowl_columns more, bowls only).
    const double bowl_reach = toward != 0 ? std::max(0.0, (r.v1 - r.v0 + 1) - 0.5 * (r.u1 - r.u0 + 1)) : 0;
    const int bowl_columns = bowls && bowl_reach - reach >= 1 ? kFootColumns - 1 : 0;
    for (int c = 0; c < columns + bowl_columns; ++c) {
      const bool bowl_only = c >= columns;
      const double mid_u = 0.5 * (r.u0 + r.u1) +
                           toward * (bowl_only ? reach + (bowl_reach - reach) * (c - columns + 1) / bowl_columns
                                     : columns > 1 ? reach * c / (columns - 1) : 0);
      for (double v = r.v0; v < h; v += 0.5) {  // the row of the shape's foot
        // A silhouette reaches at least as low as the foot: lower feet only miss the seen bottom more.
        if (foot_seen && v + 0.5 - (r.v1 + 1) > best.miss + kTieMargin) break;
        // Row v's foot lies below a column that puts the middle of the
        // shape's outline (half its height, a bowl's rim) in column mid_u:
        // seen from above, an upright axis leans out from the image's centre.
        const Eigen::Vector3d g = ray(mid_u, v);
        if (g.z() >= -1e-9) continue;
        const Eigen::Vector3d ground_hit = on_ground(g);
        double highest = std::numeric_limits<double>::infinity();  // of the silhouettes' tops
        // A size whose tops all lie higher than the region's by more than any
        // miss kept is skipped (and, as its tops are high, nearer feet are still tried).
        std::array<std::array<bool, std::size(kSizes)>, 2> too_high;  // [a bowl's][size]
        std::array<std::array<Eigen::Vector3d, std::size(kSizes)>, 2> feet;
        for (int bowl = 0; bowl < 2; ++bowl)
          for (size_t i = 0; i < std::size(kSizes); ++i) {
            const double tall = height(bowl ? kBowl : kCube, kSizes[i]);
            const Eigen::Vector3d middle = R.transpose() * (ground_hit + Eigen::Vector3d(0, 0, (bowl ? 1 : 0.5) * tall) - origin);
            const double lean = middle.z() > 1e-9 ? camera.fx * middle.x() / middle.z() + cu - (mid_u + 0.5) : 0;
            const Eigen::Vector3d shifted = ray(mid_u - lean, v);
            feet[bowl][i] = shifted.z() < -1e-9 ? on_ground(shifted) : ground_hit;
            const double top = top_centre_row(feet[bowl][i], tall);
            too_high[bowl][i] = r.v0 - top >= best.miss + kTieMargin;
            if (too_high[bowl][i]) highest = -std::numeric_limits<double>::infinity();
          }
        for (int kind = kCylinder; kind < kKinds; ++kind)
          for (size_t i = 0; i < std::size(kSizes); ++i) {
            if (too_high[kind == kBowl][i] || (kind == kBowl ? !bowls : bowl_only)) continue;
            const double size = kSizes[i];
            const Eigen::Vector3d& foot = feet[kind == kBowl][i];
            const Extent e = silhouette(kind, foot, size);
            highest = std::min(highest, e.top);
            // The top and bottom rows first (they only prune).
            const double top_row = std::abs(e.top - r.v0);
            const double bottom_row = foot_seen ? std::abs(e.bottom - (r.v1 + 1)) : std::max(0.0, r.v1 + 1 - e.bottom);
            Fit* rival = kind == kCylinder ? &cylinder : kind >= kCube ? &cube : nullptr;
            if (top_row + bottom_row >= (rival ? std::min(rival->miss, best.miss + kTieMargin) : best.miss)) continue;
            // And its width and middle at a tenth, a quarter, half and three
            // quarters of its height (near the top a cube square to the line
            // of sight is as wide as it is lower down; a cylinder's top
            // narrows; a turned cube leans to one side). A middle off towards
            // an end that borders another region costs nothing.
            ConvexHull(projected, hull);
            // The top and a seen bottom to a fraction of a pixel: the outlines'
            // mean distance over the middle columns, where seen.
            double top_sum = 0, low_sum = 0;
            int top_n = 0, low_n = 0;
            for (const auto& [u, top, low] : columns_seen) {
              const auto [a, b] = SpanAt(hull, 0, u + 0.5);
              if (!(a <= b)) continue;
              if (top >= 0) top_sum += std::abs(a - top), ++top_n;
              if (low >= 0) low_sum += std::abs(b - (low + 1)), ++low_n;
            }
            double miss = (top_n > 0 ? top_sum / top_n : top_row) + (foot_seen && low_n > 0 ? low_sum / low_n : bottom_row);
            if (kind == kBowl) miss += kBowlCost;
            for (double f : {0.1, 0.25, 0.5, 0.75}) {
              const size_t row = static_cast<size_t>(r.v0 + static_cast<int>(f * (r.v1 - r.v0)));
              const auto [lo, hi] = SpanAt(hull, 1, row + 0.5);
              const double excess = (hi > lo ? hi - lo : 0) - row_width[row];
              if (toward != 0 && hi > lo && row_width[row] > 0) {  // past a seen end costs as narrower does
                const double past_first = std::max(0.0, row_first[row] - lo), past_last = std::max(0.0, hi - (row_last[row] + 1));
                miss += kWidthWeight * (std::max(0.0, -excess) +
                                        (first_side || first_hidden[row] ? kHiddenExcess : 1) * past_first +
                                        (last_side || last_hidden[row] ? kHiddenExcess : 1) * past_last);
              } else {
                miss += kWidthWeight * (excess > 0 && side_hidden ? kHiddenExcess * excess : std::abs(excess));
              }
              if (row_width[row] == 0 || !(hi > lo)) continue;
              const double shift = 0.5 * (lo + hi) - 0.5 * (row_first[row] + row_last[row] + 1);
              if (!(shift < 0 ? first_hidden[row] : last_hidden[row])) miss += kShiftWeight * std::abs(shift);
            }
            if (rival && miss < rival->miss) *rival = {miss, kind, size, foot};
            if (miss < best.miss) best = {miss, kind, size, foot};
          }
        // Nearer feet put every top lower still (the camera is above the objects' tops).
        if (highest - r.v0 > best.miss + kTieMargin) break;
      }
    }
    // A cube and a cylinder whose silhouettes fit about as well: shading
    // decides, where the view is low (from higher up their tops' outlines
    // tell them apart, and a bevelled cube's rounded edges shade round).
    auto low = [&] {
      const Eigen::Vector3d middle = ray(0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1));
      return -middle.z() < std::sin(kMaxShadingSight * std::numbers::pi / 180) * middle.norm();
    };
    if (flat_top(best.kind) && cylinder.miss < limit && cube.miss < limit &&
        std::abs(cylinder.miss - cube.miss) < kTieMargin && low()) {
      const int shading = shaded_round(k, r);
      if (shading >= 0) best = shading ? cylinder : cube;
    }
    if (best.miss >= limit) best.miss = std::numeric_limits<double>::infinity();
    return best;
  };
  // The kMaxRegions largest regions are fitted (an image of more is not a
  // CLEVR scene: the others get no depth, and the time stays bounded).
  std::vector<size_t> largest(regions.size());
  std::iota(largest.begin(), largest.end(), 0);
  const size_t fitted = std::min(largest.size(), kMaxRegions);
  std::partial_sort(largest.begin(), largest.begin() + static_cast<std::ptrdiff_t>(fitted), largest.end(),
                    [&](size_t a, size_t b) { return regions[a].pixels > regions[b].pixels; });
  std::vector<Fit> fits(regions.size());
  std::vector<size_t> cut_from(regions.size());  // the region a part was cut from
  std::iota(cut_from.begin(), cut_from.end(), 0);
  for (size_t i = 0; i < fitted; ++i) {
    const size_t k = largest[i];
    if (regions[k].pixels >= kMinRegion) fits[k] = fit(static_cast<int>(k), regions[k]);
  }

  std::vector<Eigen::Vector2d> face_hull;
  auto columns = [w](const std::vector<Eigen::Vector2d>& polygon, int v) {  // pixels whose centres it holds
    const auto [lo, hi] = SpanAt(polygon, 1, v + 0.5);
    if (!(lo <= hi)) return std::pair<int, int>(1, 0);
    return std::pair<int, int>(static_cast<int>(std::ceil(std::clamp(lo - 0.5, 0.0, w + 0.0))),
                               static_cast<int>(std::floor(std::clamp(hi - 0.5, -1.0, w - 1.0))));
  };
  // A gray object on gray ground: its lit side may have grown into the
  // ground, leaving its top (and a dark edge) as its region, which then fits
  // badly. The ground that a shape's silhouette covers is that object's if
  // kMinLitShare of the region is brighter than the ground (of a shadow,
  // none is), the shape fits it by kSplitGain better camouflaged, the region
  // is between kMinCamouflage and kMaxCamouflage of the silhouette, and the
  // colour steps at its outline, where it ends on that ground or on the
  // region, show a side's edge (kCamouflageEdge).
  {
    const std::vector<Eigen::Vector2d> tints = mean_tints(regions.size());
    for (size_t k = 0; k < regions.size(); ++k) {
      const Region& r = regions[k];
      if (r.pixels < kMinRegion || !std::isfinite(fits[k].miss) || fits[k].miss < kSplitGain ||
          tints[k].norm() >= kMinTint || !seen_foot(static_cast<int>(k), r))
        continue;
      int lit = 0;  // its pixels brighter than their row's ground
      for (int v = r.v0; v <= r.v1; ++v)
        for (int u = r.u0; u <= r.u1; ++u)
          lit += label[index(u, v)] == static_cast<int>(k) && Brightness(rgb, u, v) > row_brightness[static_cast<size_t>(v)];
      if (lit < kMinLitShare * r.pixels) continue;
      const Fit hidden = fit(static_cast<int>(k), r, fits[k].miss - kSplitGain, true);
      if (!std::isfinite(hidden.miss)) continue;
      const Extent e = silhouette(hidden.kind, hidden.centre, hidden.size);
      ConvexHull(projected, hull);
      const int top = static_cast<int>(std::max(0.0, e.top)), bottom = static_cast<int>(std::min(h - 1.0, e.bottom));
      auto ours = [&](int u, int v) { return ground(u, v) || label[index(u, v)] == static_cast<int>(k); };
      int area = 0, steps = 0, step_sum = 0;
      for (int v = top; v <= bottom; ++v) {
        const auto [a, b] = columns(hull, v);
        area += std::max(0, b - a + 1);
        for (const auto& [at, out] : {std::pair(a, -1), std::pair(b, 1)}) {  // the largest step near each end of ours
          if (a > b || at <= kEdgeReach || at + kEdgeReach + 1 >= w || !ours(at, v)) continue;
          int largest = 0;
          for (int d = -kEdgeReach; d <= kEdgeReach; ++d)
            if (ours(at + d, v) && ours(at + d + out, v)) largest = std::max(largest, Difference(rgb, at + d, v, at + d + out, v));
          step_sum += largest, ++steps;
        }
      }
      // Or the region is the shape's top face, whole in the image, its sides
      // the very ground's colour.
      bool top_alone = false;
      if (flat_top(hidden.kind) && step_sum < kCamouflageEdge * steps && r.u0 > 0 && r.v0 > 0 && r.u1 + 1 < w && r.v1 + 1 < h) {
        const Extent f = silhouette(hidden.kind, hidden.centre, hidden.size, true);
        ConvexHull(projected, face_hull);
        int face = 0, in = 0;
        for (int v = static_cast<int>(std::max(0.0, f.top)); v <= static_cast<int>(std::min(h - 1.0, f.bottom)); ++v) {
          const auto [a, b] = columns(face_hull, v);
          face += std::max(0, b - a + 1);
          for (int u = a; u <= b; ++u) in += label[index(u, v)] == static_cast<int>(k);
        }
        top_alone = in >= kTopShare * face && in >= kTopShare * r.pixels;
      }
      if (r.pixels < kMinCamouflage * area || r.pixels > kMaxCamouflage * area ||
          (step_sum < kCamouflageEdge * steps && !top_alone) || steps == 0)
        continue;
      Region whole = r;
      for (int v = top; v <= bottom; ++v) {
        const auto [a, b] = columns(hull, v);
        for (int u = a; u <= b; ++u) {
          if (!ground(u, v)) continue;
          label[index(u, v)] = static_cast<int>(k);
          make_object(index(u, v));
          extend(whole, u, v);
        }
      }
      regions[k] = whole, fits[k] = hidden;
    }
  }
  std::vector<int> ground_before(static_cast<size_t>(h) * (w + 1), 0);  // row v's ground pixels left of u
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * (w + 1) + u;
      ground_before[i + 1] = ground_before[i] + !object[index(u, v)];
    }
  std::vector<int> region_before;  // likewise of region k, within r
  std::vector<Eigen::Vector2d> cover_hull;
  // Of region k within `r`, the part one silhouette covers best: the most
  // region pixels less kGroundCost per ground pixel (pixels of other regions
  // may hide it and cost nothing). Left in `cover_hull`; false if none gains.
  auto cover = [&](int k, const Region& r) {
    const int stride = r.u1 - r.u0 + 2;
    region_before.assign(static_cast<size_t>(r.v1 - r.v0 + 1) * stride, 0);
    for (int v = r.v0; v <= r.v1; ++v)
      for (int u = r.u0; u <= r.u1; ++u) {
        const size_t i = static_cast<size_t>(v - r.v0) * stride + (u - r.u0);
        region_before[i + 1] = region_before[i] + (label[index(u, v)] == k);
      }
    double best = 0;
    int best_u = -1, best_v = -1;
    auto try_foot = [&](int u, int v) {
      const Eigen::Vector3d g = ray(u, v);
      if (g.z() >= -1e-9) return;
      const Eigen::Vector3d foot = on_ground(g);
      for (int kind = kCylinder; kind < kKinds; kind += kind < kCube ? 1 : 2)  // cubes 15 degrees apart
        for (double size : kSizes) {
          if (top_centre_row(foot, height(kind, size)) < r.v0 - kCoverSlack) continue;  // a cheap test first
          const Extent e = silhouette(kind, foot, size);
          if (e.top < r.v0 - kCoverSlack || e.left < r.u0 - kCoverSlack || e.right > r.u1 + kCoverSlack) continue;
          ConvexHull(projected, hull);
          double gain = 0;
          for (int row = static_cast<int>(std::ceil(std::clamp(e.top - 0.5, 0.0, h + 0.0))),
                   end = static_cast<int>(std::floor(std::clamp(e.bottom - 0.5, -1.0, h - 1.0)));
               row <= end; ++row) {
            const auto [a, b] = columns(hull, row);
            if (a > b) continue;
            const size_t g0 = static_cast<size_t>(row) * (w + 1);
            gain -= kGroundCost * (ground_before[g0 + b + 1] - ground_before[g0 + a]);
            const int ra = std::max(a, r.u0), rb = std::min(b, r.u1);
            if (row < r.v0 || row > r.v1 || ra > rb) continue;
            const size_t r0 = static_cast<size_t>(row - r.v0) * stride;
            gain += region_before[r0 + rb - r.u0 + 1] - region_before[r0 + ra - r.u0];
          }
          if (gain > best) best = gain, best_u = u, best_v = v, cover_hull = hull;
        }
    };
    // Feet on a coarse grid of the region's pixels (and of the rows below it
    // down to half its height where its foot is hidden), then every pixel
    // around the best.
    const int step = std::max(1, (r.v1 - r.v0) / 16);
    const int lowest = r.v1 + (seen_foot(k, r) ? step : (r.v1 - r.v0) / 2);
    for (int v = r.v0; v <= std::min(h - 1, lowest); v += step)
      for (int u = r.u0; u <= r.u1; u += step) try_foot(u, v);
    if (best_u < 0) return false;
    const int cu = best_u, cv = best_v;
    for (int v = std::max(0, cv - step + 1); v <= std::min(h - 1, cv + step - 1); ++v)
      for (int u = std::max(0, cu - step + 1); u <= std::min(w - 1, cu + step - 1); ++u) try_foot(u, v);
    return true;
  };

  // Objects of one colour that touch in the image make one region, which one
  // shape fits badly. Such a region is cut where its outline jumps (a row
  // where its left or right end moves, or a column where its top or bottom
  // does) or across a line where most of it steps in colour (a nearer
  // object's edge), at the cut whose two parts fit best, if they miss by
  // kSplitGain less than the whole; or along the silhouette that covers it
  // best, if the part it covers alone misses by less than that and by at
  // most kPeelShare of the whole (the rest is a farther object it hides,
  // which may fit badly), unless the cut's two parts miss by kSplitGain less
  // than the peel's two; the parts may be cut again.
  std::vector<int> first(static_cast<size_t>(std::max(w, h))), last(first.size());
  std::vector<int> piece, largest_piece;  // pixels of a peel's remainder
  std::vector<std::vector<int>> other_pieces;
  size_t cuts_left = kMaxRegions;
  for (size_t k = 0; k < regions.size() && cuts_left > 0; ++k) {
    if (regions[k].pixels < 2 * kMinRegion || !std::isfinite(fits[k].miss) || fits[k].miss < kSplitGain) continue;
    const Region whole = regions[k];
    const int m = static_cast<int>(regions.size());  // the label of the cut-off part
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
          if (label[index(u, v)] != static_cast<int>(k)) continue;
          const int a = rows ? v : u, b = rows ? u : v;
          first[static_cast<size_t>(a)] = std::min(first[static_cast<size_t>(a)], b);
          last[static_cast<size_t>(a)] = std::max(last[static_cast<size_t>(a)], b);
        }
      for (int a = lo + kMinPart; a <= hi - kMinPart; ++a) {
        if (last[static_cast<size_t>(a)] < 0 || last[static_cast<size_t>(a - 1)] < 0) continue;
        const int jump = std::max(std::abs(first[static_cast<size_t>(a)] - first[static_cast<size_t>(a - 1)]),
                                  std::abs(last[static_cast<size_t>(a)] - last[static_cast<size_t>(a - 1)]));
        if (jump >= kMinJump) jumps.push_back({jump, {rows, a}});
      }
      // Lines across which most of the region steps in colour (a nearer object's edge).
      for (int a = lo + kMinPart; a <= hi - kMinPart; ++a) {
        int shared = 0, steps = 0;
        for (int b = rows ? whole.u0 : whole.v0; b <= (rows ? whole.u1 : whole.v1); ++b) {
          const int u = rows ? b : a, v = rows ? a : b, u2 = rows ? u : u - 1, v2 = rows ? v - 1 : v;
          if (label[index(u, v)] != static_cast<int>(k) || label[index(u2, v2)] != static_cast<int>(k)) continue;
          ++shared;
          steps += Difference(rgb, u, v, u2, v2) >= kEdgeStep;
        }
        if (steps >= 2 * kMinPart && steps >= kEdgeShare * shared) edges.push_back({steps, {rows, a}});
      }
    }
    auto larger = [](const auto& x, const auto& y) { return x.first > y.first; };
    std::stable_sort(jumps.begin(), jumps.end(), larger);
    if (jumps.size() > kMaxCuts) jumps.resize(kMaxCuts);
    std::stable_sort(edges.begin(), edges.end(), larger);
    for (size_t i = 0; i < std::min(edges.size(), kMaxEdgeCuts); ++i) {
      const Cut& cut = edges[i].second;
      if (std::none_of(jumps.begin(), jumps.end(), [&](const auto& j) { return j.second.rows == cut.rows && j.second.at == cut.at; }))
        jumps.push_back(edges[i]);
    }
    auto relabel = [&](const Cut& cut, int from, int to) {
      for (int v = whole.v0; v <= whole.v1; ++v)
        for (int u = whole.u0; u <= whole.u1; ++u)
          if (label[index(u, v)] == from && (cut.rows ? v : u) >= cut.at) label[index(u, v)] = to;
    };
    double best = fits[k].miss - kSplitGain;
    std::optional<Cut> chosen;
    for (const auto& [jump, cut] : jumps) {
      relabel(cut, static_cast<int>(k), m);
      const Region a = measure(static_cast<int>(k), whole), b = measure(m, whole);
      if (a.pixels >= kMinRegion && b.pixels >= kMinRegion) {
        const double miss_a = fit(static_cast<int>(k), a, best).miss;
        const double miss = miss_a < best ? miss_a + fit(m, b, best - miss_a).miss : miss_a;
        if (miss < best) best = miss, chosen = cut;
      }
      relabel({cut.rows, std::numeric_limits<int>::min()}, m, static_cast<int>(k));
    }
    // Or along the silhouette that covers it best (a nearer object: its
    // pixels one part, the rest the other).
    auto peel = [&](int from, int to) {
      for (int v = whole.v0; v <= whole.v1; ++v) {
        int a = w, b = -1;  // the cover's columns within kCoverMargin of row v
        for (int dv = -kCoverMargin; dv <= kCoverMargin; ++dv) {
          const auto [a2, b2] = columns(cover_hull, v + dv);
          if (a2 <= b2) a = std::min(a, a2 - kCoverMargin), b = std::max(b, b2 + kCoverMargin);
        }
        for (int u = whole.u0; u <= whole.u1; ++u)
          if (label[index(u, v)] == from && (u < a || u > b)) label[index(u, v)] = to;
      }
      // The largest connected piece is the other part, other pieces of
      // kMinRegion more parts; the rest stays.
      largest_piece.clear();
      other_pieces.clear();
      for (int v = whole.v0; v <= whole.v1; ++v)
        for (int u = whole.u0; u <= whole.u1; ++u) {
          if (label[index(u, v)] != to) continue;
          piece.assign(1, static_cast<int>(index(u, v)));
          label[index(u, v)] = from;
          for (size_t next = 0; next < piece.size(); ++next) {
            const int pu = piece[next] % w, pv = piece[next] / w;
            const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
            for (int d = 0; d < 4; ++d) {
              const int u2 = pu + du[d], v2 = pv + dv[d];
              if (u2 < 0 || v2 < 0 || u2 >= w || v2 >= h || label[index(u2, v2)] != to) continue;
              label[index(u2, v2)] = from;
              piece.push_back(static_cast<int>(index(u2, v2)));
            }
          }
          if (piece.size() > largest_piece.size()) std::swap(piece, largest_piece);
          if (piece.size() >= static_cast<size_t>(kMinRegion)) other_pieces.push_back(std::move(piece));
        }
      for (int i : largest_piece) label[static_cast<size_t>(i)] = to;
      for (size_t j = 0; j < other_pieces.size(); ++j)
        for (int i : other_pieces[j]) label[static_cast<size_t>(i)] = to + 1 + static_cast<int>(j);
    };
    bool peeled = false;
    if (cover(static_cast<int>(k), whole)) {
      peel(static_cast<int>(k), m);
      const Region a = measure(static_cast<int>(k), whole), b = measure(m, whole);
      if (a.pixels >= kMinRegion && b.pixels >= kMinRegion) {
        const double miss_a = fit(static_cast<int>(k), a, std::min(best, kPeelShare * fits[k].miss)).miss;
        peeled = std::isfinite(miss_a) && (!chosen || std::isfinite(fit(m, b, best + kSplitGain - miss_a).miss));
      }
      if (!peeled)
        for (int j = 0; j <= static_cast<int>(other_pieces.size()); ++j)
          relabel({true, std::numeric_limits<int>::min()}, m + j, static_cast<int>(k));
    }
    if (!peeled) {
      if (!chosen) continue;
      relabel(*chosen, static_cast<int>(k), m);
    }
    regions[k] = measure(static_cast<int>(k), whole);
    fits[k] = fit(static_cast<int>(k), regions[k]);
    for (int j = 0; j <= (peeled ? static_cast<int>(other_pieces.size()) : 0); ++j) {
      regions.push_back(measure(m + j, whole));
      cut_from.push_back(cut_from[k]);
      fits.push_back(fit(m + j, regions.back()));
    }
    --cuts_left;
    --k;  // and try the first part again
  }

  // A metal object's lit top and shaded side can differ in colour enough to
  // be two regions, each fitting badly or not at all (a top alone looks like
  // a sphere): two regions that share kMinBorder edges and a hue are joined
  // when one shape fits them together by kSplitGain better than the two alone
  // (parts of one cut are not: the cut decided).
  const std::vector<Eigen::Vector2d> tint = mean_tints(regions.size());
  std::vector<std::pair<int, int>> edges;  // between regions a < b, one per pixel edge
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int a = label[index(u, v)];
      if (a < 0) continue;
      for (const auto& [u2, v2] : {std::pair(u + 1, v), std::pair(u, v + 1)}) {
        if (u2 >= w || v2 >= h) continue;
        const int b = label[index(u2, v2)];
        if (b < 0 || b == a) continue;
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int, int>> borders;  // regions a < b that share kMinBorder edges
  for (size_t i = 0, j = 0; i < edges.size(); i = j) {
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i >= static_cast<size_t>(kMinBorder)) borders.push_back(edges[i]);
  }
  auto like_hue = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    if (x.norm() < kMinTint || y.norm() < kMinTint) return x.norm() < kMinTint && y.norm() < kMinTint;  // grays
    return x.dot(y) > std::cos(kMaxHueTurn) * x.norm() * y.norm();
  };
  size_t joins_left = kMaxRegions;
  for (const auto& [a, b] : borders) {
    const size_t ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
    if (joins_left == 0) break;
    if (regions[ia].pixels < kMinRegion || regions[ib].pixels < kMinRegion || cut_from[ia] == cut_from[ib] ||
        !like_hue(tint[ia], tint[ib]))
      continue;
    --joins_left;
    Region whole = regions[ia];
    const Region part = regions[ib];
    whole.u0 = std::min(whole.u0, part.u0), whole.u1 = std::max(whole.u1, part.u1);
    whole.v0 = std::min(whole.v0, part.v0), whole.v1 = std::max(whole.v1, part.v1);
    piece.clear();
    for (int v = part.v0; v <= part.v1; ++v)
      for (int u = part.u0; u <= part.u1; ++u)
        if (label[index(u, v)] == b) label[index(u, v)] = a, piece.push_back(static_cast<int>(index(u, v)));
    const Region joined = measure(a, whole);
    const Fit both = fit(a, joined, fits[ia].miss + fits[ib].miss - kSplitGain);
    if (std::isfinite(both.miss)) {
      regions[ia] = joined, fits[ia] = both;
      regions[ib] = Region(), fits[ib] = Fit();
    } else {
      for (int i : piece) label[static_cast<size_t>(i)] = b;
    }
  }

  // Ground that no step of at most kGroundStep joins to the most of it may
  // be an object's face of the ground's colour, taken for ground because
  // the ground elsewhere in its row is of that colour: such a patch joins
  // the region it borders most if that one then fits by kSplitGain better.
  {
    std::vector<int> patch(n, -1), sizes;
    const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
    for (size_t start = 0; start < n; ++start) {
      if (patch[start] >= 0 || !ground(static_cast<int>(start % w), static_cast<int>(start / w))) continue;
      queue.assign(1, static_cast<int>(start));
      patch[start] = static_cast<int>(sizes.size());
      for (size_t next = 0; next < queue.size(); ++next) {
        const int u = queue[next] % w, v = queue[next] / w;
        for (int d = 0; d < 4; ++d) {
          const int u2 = u + du[d], v2 = v + dv[d];
          if (u2 < 0 || v2 < 0 || u2 >= w || v2 >= h || patch[index(u2, v2)] >= 0 || !ground(u2, v2) ||
              Difference(rgb, u, v, u2, v2) > kGroundStep)
            continue;
          patch[index(u2, v2)] = patch[start];
          queue.push_back(static_cast<int>(index(u2, v2)));
        }
      }
      sizes.push_back(static_cast<int>(queue.size()));
    }
    const int most = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    std::vector<std::vector<int>> members(sizes.size());
    for (size_t i = 0; i < n; ++i)
      if (patch[i] >= 0 && patch[i] != most && sizes[static_cast<size_t>(patch[i])] >= kMinRegion / 2)
        members[static_cast<size_t>(patch[i])].push_back(static_cast<int>(i));
    std::vector<int> border(regions.size());
    for (const std::vector<int>& pixels : members) {
      if (pixels.empty()) continue;
      std::fill(border.begin(), border.end(), 0);
      for (int i : pixels)
        for (int d = 0; d < 4; ++d) {
          const int u2 = i % w + du[d], v2 = i / w + dv[d];
          if (u2 >= 0 && v2 >= 0 && u2 < w && v2 < h && label[index(u2, v2)] >= 0) ++border[static_cast<size_t>(label[index(u2, v2)])];
        }
      const size_t k = static_cast<size_t>(std::max_element(border.begin(), border.end()) - border.begin());
      if (border[k] < kMinBorder || !std::isfinite(fits[k].miss) || fits[k].miss < kSplitGain) continue;
      Region whole = regions[k];
      for (int i : pixels) label[static_cast<size_t>(i)] = static_cast<int>(k), extend(whole, i % w, i / w);
      const Region joined = measure(static_cast<int>(k), whole);
      const Fit both = fit(static_cast<int>(k), joined, fits[k].miss - kSplitGain);
      if (!std::isfinite(both.miss)) {
        for (int i : pixels) label[static_cast<size_t>(i)] = -1;
        continue;
      }
      regions[k] = joined, fits[k] = both;
      for (int i : pixels) make_object(static_cast<size_t>(i));
    }
  }
  for (size_t k = 0; k < regions.size(); ++k) {
    const Region& r = regions[k];
    if (!std::isfinite(fits[k].miss)) continue;
    const int kind = fits[k].kind;
    const double size = fits[k].size;
    const Eigen::Vector3d centre = fits[k].centre;
    const double radius = size / 2;
    const Eigen::Vector3d o = origin - centre;
    const double yaw = kind >= kCube ? cube_yaw(kind, centre) : 0, cos_yaw = std::cos(yaw), sin_yaw = std::sin(yaw);
    const double half_height = height(kind, size) / 2;
    if (solids != nullptr)
      solids->push_back({kind == kCylinder ? Shape::kCylinder
                         : kind == kSphere ? Shape::kSphere
                         : kind == kBowl   ? Shape::kBowl
                                           : Shape::kCube,
                         Box{centre + Eigen::Vector3d(0, 0, half_height), Eigen::Vector3d(radius, radius, half_height), yaw},
                         r.pixels / (r.pixels + kScorePixels) / (1 + fits[k].miss / kScoreMiss)});
    for (int v = r.v0; v <= r.v1; ++v)
      for (int u = r.u0; u <= r.u1; ++u) {
        if (label[index(u, v)] != static_cast<int>(k)) continue;
        const Eigen::Vector3d d = ray(u, v);
        double t = -1;  // where the ray meets the shape, in depth along the optical axis
        if (kind >= kCube) {  // the slabs of the cube, in its own axes
          const Eigen::Vector3d ol(cos_yaw * o.x() + sin_yaw * o.y(), -sin_yaw * o.x() + cos_yaw * o.y(), o.z() - radius);
          const Eigen::Vector3d dl(cos_yaw * d.x() + sin_yaw * d.y(), -sin_yaw * d.x() + cos_yaw * d.y(), d.z());
          double t0 = 0, t1 = std::numeric_limits<double>::infinity();
          for (int axis = 0; axis < 3; ++axis) {
            if (std::abs(dl[axis]) < 1e-12) {
              if (std::abs(ol[axis]) > radius) t1 = -1;
              continue;
            }
            const double e0 = (-radius - ol[axis]) / dl[axis], e1 = (radius - ol[axis]) / dl[axis];
            t0 = std::max(t0, std::min(e0, e1));
            t1 = std::min(t1, std::max(e0, e1));
          }
          if (t0 <= t1 && t0 > 0) t = t0;
        } else if (kind == kSphere || kind == kBowl) {  // |o - (0, 0, radius) + t d| = radius
          const Eigen::Vector3d q = o - Eigen::Vector3d(0, 0, radius);
          const double a = d.squaredNorm(), b = q.dot(d), c = q.squaredNorm() - radius * radius;
          if (b * b - a * c >= 0) {
            const double root = std::sqrt(b * b - a * c);
            t = (-b - root) / a;
            // A bowl's outside below the rim; else, over the rim, its inside.
            if (kind == kBowl && q.z() + t * d.z() > 0) t = (-b + root) / a;
            if (kind == kBowl && q.z() + t * d.z() > 0) t = -1;
          }
        } else {
          // The side: |(o + t d)_xy| = radius, 0 <= z <= size; or the top.
          const double a = d.head<2>().squaredNorm(), b = o.head<2>().dot(d.head<2>()),
                       c = o.head<2>().squaredNorm() - radius * radius;
          if (a > 1e-12 && b * b - a * c >= 0) {
            const double side = (-b - std::sqrt(b * b - a * c)) / a;
            const double z = o.z() + side * d.z();
            if (z >= 0 && z <= size) t = side;
          }
          if (t < 0 && d.z() < -1e-9) {
            const double top = (size - o.z()) / d.z();
            if ((o + top * d).head<2>().norm() <= radius) t = top;
          }
        }
        if (t > 0) depth.at(u, v) = static_cast<float>(t);
      }
  }
  return depth;
}

StatusOr<ImageDepth> FuseFromGround(FeatureMap& map, const ImageRgb8& rgb, const Camera& camera) {
  const int factor = (rgb.width + kMaxLiftWidth - 1) / kMaxLiftWidth;
  if (factor > 1) {  // pixel (u, v) is the one nearest the middle of the block from (factor u, factor v)
    ImageRgb8 small(rgb.width / factor, rgb.height / factor, 3);
    for (int v = 0; v < small.height; ++v)
      for (int u = 0; u < small.width; ++u)
        for (int c = 0; c < 3; ++c) small.at(u, v, c) = rgb.at(factor * u + factor / 2, factor * v + factor / 2, c);
    Camera scaled = camera;
    scaled.width = small.width, scaled.height = small.height;
    scaled.fx /= factor, scaled.fy /= factor;  // K's pixel centres are whole: old pixel factor u + factor / 2 is u
    scaled.cx = (camera.cx - factor / 2) / factor, scaled.cy = (camera.cy - factor / 2) / factor;
    return FuseFromGround(map, small, scaled);
  }
  ImageMask guessed;
  std::vector<Solid> solids;
  ImageDepth depth = DepthFromGround(rgb, camera, &guessed, &solids);
  ELS_RETURN_IF_ERROR(map.Fuse(rgb, depth, camera, &guessed, &solids));
  return depth;
}

}  // namespace els
