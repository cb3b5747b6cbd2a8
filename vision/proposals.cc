#include "vision/proposals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "world/intersection.h"

namespace els {
namespace {

using Voxel = std::array<int, 3>;

constexpr double kWideRatio = 1.6;  // footprint over height beyond which an object is a bowl
constexpr int kArcGap = 6;          // cells between two arcs of one bowl's rim
constexpr int kMaxErosion = 6;      // cells a footprint is eroded by, at most, to part touching objects

// 26-connected components of the occupied voxels above the floor layer.
std::vector<std::vector<Voxel>> Components(const FeatureMap& map, int min_voxels) {
  const MapGrid& g = map.grid();
  std::vector<uint8_t> seen(map.size(), 0);
  std::vector<std::vector<Voxel>> components;
  std::vector<Voxel> stack;
  for (int z = 1; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const size_t start = map.Index(x, y, z);
        if (seen[start] || !map.occupied(start)) continue;
        seen[start] = 1;
        std::vector<Voxel> component;
        stack.assign(1, {x, y, z});
        while (!stack.empty()) {
          const Voxel v = stack.back();
          stack.pop_back();
          component.push_back(v);
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const int a = v[0] + dx, b = v[1] + dy, c = v[2] + dz;
                if (a < 0 || b < 0 || c < 1 || a >= g.nx || b >= g.ny || c >= g.nz) continue;
                const size_t i = map.Index(a, b, c);
                if (seen[i] || !map.occupied(i)) continue;
                seen[i] = 1;
                stack.push_back({a, b, c});
              }
        }
        if (static_cast<int>(component.size()) >= min_voxels) components.push_back(std::move(component));
      }
  return components;
}

// A thin rim seen at a grazing angle breaks into arcs: two components, each
// wider than any CLEVR shape of its height, that come within kArcGap cells
// of each other and together have a bowl's wide footprint are one object.
void Footprint(const std::vector<Voxel>& c, Eigen::Array2i& lo, Eigen::Array2i& hi, int& top) {
  lo = Eigen::Array2i(c[0][0], c[0][1]), hi = lo, top = 0;
  for (const Voxel& v : c) {
    lo = lo.min(Eigen::Array2i(v[0], v[1])), hi = hi.max(Eigen::Array2i(v[0], v[1]));
    top = std::max(top, v[2]);
  }
}

bool Arcs(const std::vector<Voxel>& a, const std::vector<Voxel>& b) {
  Eigen::Array2i alo, ahi, blo, bhi;
  int atop, btop;
  Footprint(a, alo, ahi, atop);
  Footprint(b, blo, bhi, btop);
  // Each is wider than any CLEVR shape of its height: an arc, not an object.
  if ((ahi - alo + 1).maxCoeff() <= kWideRatio * (atop + 1) || (bhi - blo + 1).maxCoeff() <= kWideRatio * (btop + 1))
    return false;
  const Eigen::Array2i extent = ahi.max(bhi) - alo.min(blo) + 1;
  const double height = std::max(atop, btop) + 1;
  if (extent.minCoeff() <= kWideRatio * height || extent.maxCoeff() > 1.4 * extent.minCoeff()) return false;
  if (((blo - ahi).max(alo - bhi) > kArcGap).any()) return false;  // their rectangles are too far apart
  // Whether a cell of `a` lies within kArcGap cells of one of `b`'s: b's
  // footprint as a bitmap, so a large component costs linear time.
  const Eigen::Array2i size = bhi - blo + 1;
  std::vector<uint8_t> in_b(static_cast<size_t>(size.x()) * size.y(), 0);
  for (const Voxel& v : b) in_b[static_cast<size_t>(v[1] - blo.y()) * size.x() + (v[0] - blo.x())] = 1;
  for (const Voxel& v : a)
    for (int y = std::max(v[1] - kArcGap, blo.y()); y <= std::min(v[1] + kArcGap, bhi.y()); ++y)
      for (int x = std::max(v[0] - kArcGap, blo.x()); x <= std::min(v[0] + kArcGap, bhi.x()); ++x)
        if (in_b[static_cast<size_t>(y - blo.y()) * size.x() + (x - blo.x())]) return true;
  return false;
}

void JoinArcs(std::vector<std::vector<Voxel>>& components) {
  for (bool joined = true; joined;) {
    joined = false;
    for (size_t i = 0; i < components.size() && !joined; ++i)
      for (size_t j = i + 1; j < components.size() && !joined; ++j)
        if (Arcs(components[i], components[j])) {
          components[i].insert(components[i].end(), components[j].begin(), components[j].end());
          components.erase(components.begin() + static_cast<long>(j));
          joined = true;
        }
  }
}

// Whether a component's footprint is wider than any CLEVR shape of its height.
bool Wide(const MapGrid& g, const std::vector<Voxel>& c) {
  Eigen::Array2i lo, hi;
  int top;
  Footprint(c, lo, hi, top);
  return (hi - lo + 1).maxCoeff() * g.voxel_m > kWideRatio * (g.min_corner.z() + (top + 1) * g.voxel_m);
}

// Objects that touch make one component, as wide as a bowl's. Its footprint
// eroded a cell at a time (up to kMaxErosion) may part: then each footprint
// cell goes to the part it is nearest through the footprint, and if every
// part keeps min_voxels and is narrow enough for one object, the parts are
// components of their own. (A bowl's rim erodes away, or into arcs as wide as
// it.)
void SplitTouching(const MapGrid& g, int min_voxels, std::vector<std::vector<Voxel>>& components) {
  std::vector<std::vector<Voxel>> split, pieces;
  std::vector<uint8_t> footprint, kept, eroded;
  std::vector<int> part, queue;
  for (std::vector<Voxel>& c : components) {
    if (!Wide(g, c)) {
      split.push_back(std::move(c));
      continue;
    }
    Eigen::Array2i lo, hi;
    int top;
    Footprint(c, lo, hi, top);
    const int nx = hi.x() - lo.x() + 3, ny = hi.y() - lo.y() + 3;  // a cell of margin around it
    auto at = [&](int x, int y) { return static_cast<size_t>(y - lo.y() + 1) * nx + (x - lo.x() + 1); };
    footprint.assign(static_cast<size_t>(nx) * ny, 0);
    for (const Voxel& v : c) footprint[at(v[0], v[1])] = 1;
    // Spreads the labels of the cells queued from `from` on through `mask` (8-connected).
    auto spread = [&](const std::vector<uint8_t>& mask, size_t from) {
      for (size_t next = from; next < queue.size(); ++next)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const size_t j = static_cast<size_t>(queue[next] + dy * nx + dx);
            if (!mask[j] || part[j] >= 0) continue;
            part[j] = part[static_cast<size_t>(queue[next])];
            queue.push_back(static_cast<int>(j));
          }
    };
    int parts = 0;
    kept = footprint;
    for (int erosion = 1; erosion <= kMaxErosion && parts < 2; ++erosion) {
      eroded.assign(kept.size(), 0);
      for (int y = 1; y + 1 < ny; ++y)
        for (int x = 1; x + 1 < nx; ++x) {
          const size_t i = static_cast<size_t>(y) * nx + x;
          eroded[i] = kept[i] && kept[i - 1] && kept[i + 1] && kept[i - nx] && kept[i + nx];
        }
      kept.swap(eroded);
      part.assign(kept.size(), -1);
      queue.clear();
      parts = 0;
      for (size_t start = 0; start < kept.size(); ++start) {  // the pieces left
        if (!kept[start] || part[start] >= 0) continue;
        part[start] = parts++;
        queue.push_back(static_cast<int>(start));
        spread(kept, queue.size() - 1);
      }
    }
    bool parted = false;
    if (parts >= 2) {
      spread(footprint, 0);  // grown back, nearest first
      for (size_t i = 0; i < footprint.size() && parts >= 2; ++i)
        if (footprint[i] && part[i] < 0) parts = 0;  // arcs joined (a bowl's rim) that no piece reaches
    }
    if (parts >= 2) {
      pieces.assign(static_cast<size_t>(parts), {});
      for (const Voxel& v : c) pieces[static_cast<size_t>(part[at(v[0], v[1])])].push_back(v);
      parted = std::all_of(pieces.begin(), pieces.end(), [&](const std::vector<Voxel>& p) {
        return static_cast<int>(p.size()) >= min_voxels && !Wide(g, p);
      });
    }
    if (!parted) {
      split.push_back(std::move(c));
      continue;
    }
    for (std::vector<Voxel>& p : pieces) split.push_back(std::move(p));
  }
  components.swap(split);
}

// The centre of a circle of known radius through the cells (Gauss-Newton
// from `start`): a rim whose back is hidden still shows its full width.
Eigen::Vector2d FitCenter(const std::vector<Eigen::Vector2d>& cells, double radius, Eigen::Vector2d c) {
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
    Eigen::Vector2d Jtr = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : cells) {
      const Eigen::Vector2d d = c - p;
      const double n = d.norm();
      if (n < 1e-9) continue;
      const Eigen::Vector2d j = d / n;
      JtJ += j * j.transpose();
      Jtr += j * (n - radius);
    }
    const Eigen::Vector2d step = JtJ.ldlt().solve(-Jtr);
    c += step;
    if (step.norm() < 1e-6) break;
  }
  return c;
}

// A bowl partly hidden shows an arc of its rim: footprint cells close to a
// circle (least squares, Kasa's fit) as wide as the object is high, that
// span a quarter turn or more. Sets the circle.
bool RimArc(const std::vector<Eigen::Vector2d>& cells, double height, double voxel, Eigen::Vector2d& center,
            double& radius) {
  if (cells.size() < 12) return false;
  Eigen::MatrixXd A(cells.size(), 3);
  Eigen::VectorXd b(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    A.row(static_cast<long>(i)) << cells[i].x(), cells[i].y(), 1;
    b[static_cast<long>(i)] = -cells[i].squaredNorm();
  }
  const Eigen::Vector3d k = A.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d c(-k[0] / 2, -k[1] / 2);
  const double r2 = c.squaredNorm() - k[2];
  if (!(r2 > 0)) return false;
  const double r = std::sqrt(r2);
  if (r < 0.7 * height || r > 1.4 * height) return false;
  double squared = 0;
  std::vector<double> angles;
  for (const Eigen::Vector2d& p : cells) {
    squared += std::pow((p - c).norm() - r, 2);
    angles.push_back(std::atan2(p.y() - c.y(), p.x() - c.x()));
  }
  if (std::sqrt(squared / static_cast<double>(cells.size())) > 2 * voxel) return false;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * std::numbers::pi - angles.back();
  for (size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  if (2 * std::numbers::pi - gap < std::numbers::pi / 2) return false;
  center = c;
  radius = r + voxel / 2;  // the cells straddle the wall; its outside is half a cell further
  return true;
}

Proposal Fit(const FeatureMap& map, const std::vector<Voxel>& voxels) {
  const MapGrid& g = map.grid();
  int top = 0;
  for (const Voxel& v : voxels) top = std::max(top, v[2]);
  const double height = g.min_corner.z() + (top + 1) * g.voxel_m;
  const double r = std::max(g.voxel_m, height / 2);
  // The footprint's cells (centres, world xy) and its centroid.
  std::vector<Eigen::Vector2d> seen;
  std::vector<uint8_t> in_footprint(static_cast<size_t>(g.nx) * g.ny, 0);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Voxel& v : voxels) {
    uint8_t& flag = in_footprint[static_cast<size_t>(v[1]) * g.nx + v[0]];
    if (flag) continue;
    flag = 1;
    seen.push_back(map.Center(v[0], v[1], 0).head<2>());
    centroid += seen.back();
  }
  centroid /= static_cast<double>(seen.size());
  // A footprint much wider than the height is a bowl's: round, its rim seen
  // whole from above, so its box is the footprint's square.
  Eigen::Vector2d low = seen[0], high = seen[0];
  for (const Eigen::Vector2d& c : seen) low = low.cwiseMin(c), high = high.cwiseMax(c);
  const Eigen::Vector2d extent = (high - low).array() + g.voxel_m;
  Eigen::Vector2d rim_center = (low + high) / 2;
  double rim_radius = extent.maxCoeff() / 2;
  const bool wide = extent.maxCoeff() > kWideRatio * height;
  if (wide) rim_center = FitCenter(seen, rim_radius - g.voxel_m, rim_center);
  if (wide || RimArc(seen, height, g.voxel_m, rim_center, rim_radius)) {
    Proposal p;
    p.box.center << rim_center, height / 2;
    p.box.half_extents = {rim_radius, rim_radius, height / 2};
    p.voxels = static_cast<int>(voxels.size());
    p.score = 1 - std::exp(-p.voxels / 100.0);
    return p;
  }
  // Cells seen free at mid-height near the component, and at three quarters
  // of its height (there a sphere is 0.85 r wide; a nearer object may hide
  // the middle but not the top).
  const int reach = static_cast<int>(std::ceil(3 * r / g.voxel_m)) + 1;
  const int cx = static_cast<int>((centroid.x() - g.min_corner.x()) / g.voxel_m);
  const int cy = static_cast<int>((centroid.y() - g.min_corner.y()) / g.voxel_m);
  std::vector<Eigen::Vector2d> free, free_high;
  for (auto [z_m, cells] : {std::pair{r, &free}, std::pair{1.5 * r, &free_high}}) {
    const int z = std::clamp(static_cast<int>((z_m - g.min_corner.z()) / g.voxel_m), 0, g.nz - 1);
    for (int y = std::max(0, cy - reach); y <= std::min(g.ny - 1, cy + reach); ++y)
      for (int x = std::max(0, cx - reach); x <= std::min(g.nx - 1, cx + reach); ++x) {
        const size_t i = map.Index(x, y, z);
        if (map.free(i) > 0 && !map.occupied(i) && !in_footprint[static_cast<size_t>(y) * g.nx + x])
          cells->push_back(map.Center(x, y, z).head<2>());
      }
  }
  // Search yaw and centre: the footprint inside the box, the fewest free
  // cells in it; ties share the centre (their mean).
  // Whatever the shape, an object fills the disc of radius r at mid-height
  // (a cube's corners reach further); free cells there rule a place out.
  const double inside = r - 0.5 * g.voxel_m;
  constexpr double kHighRadius = 0.85;
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_center = centroid;
  double best_yaw = 0;
  int best_free = 0;
  for (int step = 0; step < 6; ++step) {
    const double yaw = step * std::numbers::pi / 12;
    const Eigen::Vector2d a(std::cos(yaw), std::sin(yaw)), b(-std::sin(yaw), std::cos(yaw));
    double amin = 1e9, amax = -1e9, bmin = 1e9, bmax = -1e9;
    for (const Eigen::Vector2d& p : seen) {
      amin = std::min(amin, a.dot(p)), amax = std::max(amax, a.dot(p));
      bmin = std::min(bmin, b.dot(p)), bmax = std::max(bmax, b.dot(p));
    }
    // Centres that keep every seen cell inside: [max - r, min + r] per axis
    // (its midpoint, if the footprint is wider than the box).
    const double overflow = std::max(0.0, amax - amin - 2 * r) + std::max(0.0, bmax - bmin - 2 * r);
    double a0 = amax - r, a1 = amin + r, b0 = bmax - r, b1 = bmin + r;
    if (a0 > a1) a0 = a1 = (a0 + a1) / 2;
    if (b0 > b1) b0 = b1 = (b0 + b1) / 2;
    const int na = std::min(12, 1 + static_cast<int>((a1 - a0) / (0.5 * g.voxel_m)));
    const int nb = std::min(12, 1 + static_cast<int>((b1 - b0) / (0.5 * g.voxel_m)));
    int least = std::numeric_limits<int>::max(), ties = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) {
        const double sa = na == 1 ? (a0 + a1) / 2 : a0 + (a1 - a0) * i / (na - 1);
        const double sb = nb == 1 ? (b0 + b1) / 2 : b0 + (b1 - b0) * j / (nb - 1);
        int count = 0;
        const Eigen::Vector2d c = sa * a + sb * b;
        for (const Eigen::Vector2d& f : free) count += (f - c).squaredNorm() < inside * inside;
        for (const Eigen::Vector2d& f : free_high) count += (f - c).squaredNorm() < kHighRadius * kHighRadius * inside * inside;
        if (count < least) least = count, ties = 0, sum.setZero();
        if (count == least) ++ties, sum += sa * a + sb * b;
      }
    // A footprint wider than the box costs like free cells in it.
    const double cost = least + overflow / g.voxel_m * 4;
    if (cost < best_cost - 1e-9) {
      best_cost = cost;
      best_center = sum / ties;
      best_yaw = yaw;
      best_free = least;
    }
  }
  Proposal p;
  p.box.center = {best_center.x(), best_center.y(), r};
  p.box.half_extents = {r, r, r};
  p.box.yaw_rad = best_yaw;
  p.voxels = static_cast<int>(voxels.size());
  const double cells = std::max(1.0, std::numbers::pi * inside * inside / (g.voxel_m * g.voxel_m));
  p.score = std::max(0.01, 1 - 4 * best_free / cells) * (1 - std::exp(-p.voxels / 100.0));
  return p;
}

}  // namespace

std::vector<Proposal> ProposeBoxes(const FeatureMap& map, const ProposalOptions& options) {
  std::vector<Proposal> proposals;
  if (map.shaped_only()) {
    for (const Solid& solid : map.solids()) {
      int voxels = 0;
      map.ForEachVoxelIn(solid.box, [&](size_t i) { voxels += map.occupied(i); });
      proposals.push_back({solid.box, solid.score, voxels});
    }
  } else {
    std::vector<std::vector<Voxel>> components = Components(map, options.min_voxels);
    JoinArcs(components);
    SplitTouching(map.grid(), options.min_voxels, components);
    for (const std::vector<Voxel>& component : components) proposals.push_back(Fit(map, component));
  }
  std::stable_sort(proposals.begin(), proposals.end(),
                   [](const Proposal& a, const Proposal& b) { return a.score > b.score; });
  // Suppression: objects do not interpenetrate, so a box that overlaps a
  // better one (3D IoU above 0.1) is a fragment of it.
  std::vector<Proposal> kept;
  for (const Proposal& p : proposals)
    if (std::none_of(kept.begin(), kept.end(), [&p](const Proposal& k) { return IouAbove(p.box, k.box, 0.1); }))
      kept.push_back(p);
  return kept;
}

}  // namespace els
