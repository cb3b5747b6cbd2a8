// The shape fit: each region is one of CLEVR's solids standing on the
// ground, whichever kind, size and foot make a silhouette that best matches
// the region's outline (ground_lifting.h says how).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "vision/lifting/lifter.h"

namespace els {
namespace {

double Height(int kind, double size) { return kind == kLiftedBowl ? size / 2 : size; }

}  // namespace

// A cube's yaw: the line of sight to its foot, turned (the line's angle kept
// for the last foot: the fits try every turn at each).
double Lifter::CubeYaw(int kind, const Eigen::Vector3d& foot) {
  if (foot.head<2>() != sight_foot_)
    sight_foot_ = foot.head<2>(), sight_ = std::atan2(foot.y() - origin_.y(), foot.x() - origin_.x());
  return sight_ + (kind - kLiftedCube) * std::numbers::pi / (2 * o_.cube_yaws);
}

// The image extent of the silhouette of a shape of width `size` (a cube's
// side) standing at `foot` (`top_only`: of a cube's or cylinder's top face);
// its projected points are left in `projected_`.
Extent Lifter::Silhouette(int kind, const Eigen::Vector3d& foot, double size, bool top_only) {
  projected_.clear();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Extent e{kInf, -kInf, kInf, -kInf};
  auto add = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = R_.transpose() * (p - origin_);
    if (c.z() <= 1e-9) return;
    const double u = camera_.fx * c.x() / c.z() + cu_, v = camera_.fy * c.y() / c.z() + cv_;
    projected_.emplace_back(u, v);
    e.top = std::min(e.top, v);
    e.bottom = std::max(e.bottom, v);
    e.left = std::min(e.left, u);
    e.right = std::max(e.right, u);
  };
  const double radius = size / 2;
  if (kind == kLiftedSphere || kind == kLiftedBowl) {
    // The circle where the lines of sight touch the sphere (a bowl's: below
    // its rim, a sphere's about its centre), and the sphere's top or the rim.
    const Eigen::Vector3d centre = foot + Eigen::Vector3d(0, 0, radius), to_eye = origin_ - centre;
    const double share = radius * radius / to_eye.squaredNorm();
    if (share >= 1) return e;
    const double rim = radius * std::sqrt(1 - share);
    const Eigen::Vector3d middle = centre + share * to_eye, a = rim * to_eye.unitOrthogonal(),
                          b = to_eye.normalized().cross(a);
    for (const Eigen::Vector2d& c : circle_) {
      const Eigen::Vector3d p = middle + c.x() * a + c.y() * b;
      if (kind == kLiftedSphere || p.z() <= centre.z()) add(p);
      if (kind == kLiftedBowl) add(centre + Eigen::Vector3d(radius * c.x(), radius * c.y(), 0));
    }
    if (kind == kLiftedSphere) add(foot + Eigen::Vector3d(0, 0, size));
    return e;
  }
  if (kind >= kLiftedCube) {
    const double yaw = CubeYaw(kind, foot), c = std::cos(yaw), s = std::sin(yaw);
    for (int i = top_only ? 4 : 0; i < 8; ++i) {
      const double x = (i & 1 ? 1 : -1) * radius, y = (i & 2 ? 1 : -1) * radius;
      add(foot + Eigen::Vector3d(c * x - s * y, s * x + c * y, i & 4 ? size : 0));
    }
    return e;
  }
  for (const Eigen::Vector2d& c : circle_) {  // a cylinder: its two rims
    const Eigen::Vector3d ring(radius * c.x(), radius * c.y(), 0);
    if (!top_only) add(foot + ring);
    add(foot + ring + Eigen::Vector3d(0, 0, size));
  }
  return e;
}

// The image row of the centre of the top of a shape of height `size`
// standing at `foot` (-infinity behind the camera): its silhouette's top is no lower.
double Lifter::TopCentreRow(const Eigen::Vector3d& foot, double size) const {
  const Eigen::Vector3d top = R_.transpose() * (foot + Eigen::Vector3d(0, 0, size) - origin_);
  return top.z() <= 1e-9 ? -std::numeric_limits<double>::infinity() : camera_.fy * top.y() / top.z() + cv_;
}

// Whether region k's side is shaded like a cylinder's (brightness varying
// smoothly across it) rather than a cube's (one or two flat faces): of the
// columns' mean brightness across the shading band of its height, the share
// of the variance that the best two flat pieces leave. -1: too even to tell.
int Lifter::ShadedRound(int k, const Region& r) {
  profile_.clear();
  const int top = r.v0 + static_cast<int>(o_.shading_top * (r.v1 - r.v0)),
            bottom = r.v0 + static_cast<int>(o_.shading_bottom * (r.v1 - r.v0));
  for (int u = r.u0; u <= r.u1; ++u) {
    int sum = 0, count = 0;
    for (int v = top; v <= bottom; ++v)
      if (label_[Index(u, v)] == k) sum += Brightness(rgb_, u, v), ++count;
    if (count >= 3) profile_.push_back(static_cast<double>(sum) / count);
  }
  if (profile_.size() < 6) return -1;
  const size_t m = profile_.size() - 2;  // without the first and last column (half outline)
  double total = 0, square = 0;
  for (size_t i = 1; i <= m; ++i) total += profile_[i], square += profile_[i] * profile_[i];
  const double variance = square - total * total / m;
  if (variance < o_.min_shading * o_.min_shading * m) return -1;
  double left = 0, left_square = 0, best = variance;
  for (size_t i = 1; i < m; ++i) {  // the first i columns one face, the rest the other
    left += profile_[i], left_square += profile_[i] * profile_[i];
    const double right = total - left, right_square = square - left_square;
    best = std::min(best, left_square - left * left / i + right_square - right * right / (m - i));
  }
  return best >= o_.curved_share * variance ? 1 : 0;
}

int Lifter::Lowest(int k, const Region& r, int u) const {
  int low = r.v1;
  while (low >= r.v0 && label_[Index(u, low)] != k) --low;
  return low;
}

// Whether region k's foot is seen: ground lies right below its lowest rows
// and below more of its columns' lowest pixels than other regions do (a
// pixel of ground may show between a nearer object and one it hides).
bool Lifter::SeenFoot(int k, const Region& r) const {
  int ground = 0, other = 0;
  bool contact = false;
  for (int u = r.u0; u <= r.u1; ++u) {
    const int low = Lowest(k, r, u);
    if (low < r.v0 || low + 1 >= h_) continue;
    if (label_[Index(u, low + 1)] >= 0) {
      ++other;
    } else if (GroundBelow(u, low)) {
      ++ground;
      contact = contact || low >= r.v1 - 2;
    }
  }
  return contact && ground > other;
}

ShapeFit Lifter::Fit(int k, const Region& r, double limit, bool camouflaged) {
  row_width_.resize(static_cast<size_t>(h_));
  row_first_.resize(static_cast<size_t>(h_));
  row_last_.resize(static_cast<size_t>(h_));
  first_hidden_.resize(static_cast<size_t>(h_));
  last_hidden_.resize(static_cast<size_t>(h_));
  ShapeFit best, cylinder, cube;  // the best of all, of cylinders, of cubes
  best.miss = cylinder.miss = cube.miss = limit;
  // Each row's width; and, as a nearer object may hide a side (then the
  // silhouette may be wider than the region), the rows whose left or right
  // end borders another region.
  int side_blocked = 0, firsts = 0, lasts = 0;  // rows hidden at either end, at the first, at the last
  for (int v = r.v0; v <= r.v1; ++v) {
    int count = 0, a = -1, b = -1;
    for (int u = r.u0; u <= r.u1; ++u)
      if (label_[Index(u, v)] == k) {
        ++count;
        if (a < 0) a = u;
        b = u;
      }
    row_width_[static_cast<size_t>(v)] = count;
    row_first_[static_cast<size_t>(v)] = a;
    row_last_[static_cast<size_t>(v)] = b;
    if (count == 0) continue;
    auto other = [&](int u) {
      if (u < 0 || u >= w_) return false;
      return label_[Index(u, v)] >= 0 ? label_[Index(u, v)] != k : camouflaged && IsGround(u, v);
    };
    first_hidden_[static_cast<size_t>(v)] = other(a - 1);
    last_hidden_[static_cast<size_t>(v)] = other(b + 1);
    side_blocked += first_hidden_[static_cast<size_t>(v)] || last_hidden_[static_cast<size_t>(v)];
    firsts += first_hidden_[static_cast<size_t>(v)];
    lasts += last_hidden_[static_cast<size_t>(v)];
  }
  const bool foot_seen = !camouflaged && SeenFoot(k, r);
  // About outline_columns of the middle half's columns: their top pixel
  // where no region lies above it, their bottom pixel where ground lies
  // below it (-1: not seen).
  columns_seen_.clear();
  const int stride = std::max(1, (r.u1 - r.u0) / 2 / o_.outline_columns);
  for (int u = r.u0 + (r.u1 - r.u0) / 4; u <= r.u1 - (r.u1 - r.u0) / 4; u += stride) {
    int top = r.v0;
    while (top <= r.v1 && label_[Index(u, top)] != k) ++top;
    if (top > r.v1) continue;
    const int low = Lowest(k, r, u);
    const bool top_seen = top == 0 || label_[Index(u, top - 1)] < 0;
    columns_seen_.push_back({u, top_seen ? top : -1, GroundBelow(u, low) ? low : -1});
  }
  const double hidden_rows = o_.hidden_side * (r.v1 - r.v0 + 1);
  const bool side_hidden = side_blocked > hidden_rows;
  const bool first_side = firsts > hidden_rows, last_side = lasts > hidden_rows;
  // When one side only may be hidden, the middle may lie behind it: feet
  // are also tried below columns towards it, as far as half the region's
  // height (about a shape's width) from its other end.
  const int toward = last_side && !first_side ? 1 : first_side && !last_side ? -1 : 0;
  const double reach = toward != 0 ? std::max(0.0, 0.5 * (r.v1 - r.v0 + 1) - 0.5 * (r.u1 - r.u0 + 1)) : 0;
  const int columns = reach >= 1 ? o_.foot_columns : 1;
  // A bowl is fitted where its foot is seen and its outline is, but for one side.
  const bool bowls = foot_seen && (!side_hidden || toward != 0);
  // A bowl is twice as wide as it is tall: its feet are tried further on, as far
  // as the region's height from its other end (bowl_columns more, bowls only).
  const double bowl_reach = toward != 0 ? std::max(0.0, (r.v1 - r.v0 + 1) - 0.5 * (r.u1 - r.u0 + 1)) : 0;
  const int bowl_columns = bowls && bowl_reach - reach >= 1 ? o_.foot_columns - 1 : 0;
  for (int c = 0; c < columns + bowl_columns; ++c) {
    const bool bowl_only = c >= columns;
    const double mid_u = 0.5 * (r.u0 + r.u1) +
                         toward * (bowl_only ? reach + (bowl_reach - reach) * (c - columns + 1) / bowl_columns
                                   : columns > 1 ? reach * c / (columns - 1) : 0);
    for (double v = r.v0; v < h_; v += 0.5) {  // the row of the shape's foot
      // A silhouette reaches at least as low as the foot: lower feet only miss the seen bottom more.
      if (foot_seen && v + 0.5 - (r.v1 + 1) > best.miss + o_.tie_margin) break;
      // Row v's foot lies below a column that puts the middle of the
      // shape's outline (half its height, a bowl's rim) in column mid_u:
      // seen from above, an upright axis leans out from the image's centre.
      const Eigen::Vector3d g = Ray(mid_u, v);
      if (g.z() >= -1e-9) continue;
      const Eigen::Vector3d ground_hit = OnGround(g);
      double highest = std::numeric_limits<double>::infinity();  // of the silhouettes' tops
      // A size whose tops all lie higher than the region's by more than any
      // miss kept is skipped (and, as its tops are high, nearer feet are still tried).
      std::array<std::array<bool, std::size(kLiftedSizes)>, 2> too_high;  // [a bowl's][size]
      std::array<std::array<Eigen::Vector3d, std::size(kLiftedSizes)>, 2> feet;
      for (int bowl = 0; bowl < 2; ++bowl)
        for (size_t i = 0; i < std::size(kLiftedSizes); ++i) {
          const double tall = Height(bowl ? kLiftedBowl : kLiftedCube, kLiftedSizes[i]);
          const Eigen::Vector3d middle =
              R_.transpose() * (ground_hit + Eigen::Vector3d(0, 0, (bowl ? 1 : 0.5) * tall) - origin_);
          const double lean = middle.z() > 1e-9 ? camera_.fx * middle.x() / middle.z() + cu_ - (mid_u + 0.5) : 0;
          const Eigen::Vector3d shifted = Ray(mid_u - lean, v);
          feet[bowl][i] = shifted.z() < -1e-9 ? OnGround(shifted) : ground_hit;
          const double top = TopCentreRow(feet[bowl][i], tall);
          too_high[bowl][i] = r.v0 - top >= best.miss + o_.tie_margin;
          if (too_high[bowl][i]) highest = -std::numeric_limits<double>::infinity();
        }
      for (int kind = kLiftedCylinder; kind < kinds(); ++kind)
        for (size_t i = 0; i < std::size(kLiftedSizes); ++i) {
          if (too_high[kind == kLiftedBowl][i] || (kind == kLiftedBowl ? !bowls : bowl_only)) continue;
          const double size = kLiftedSizes[i];
          const Eigen::Vector3d& foot = feet[kind == kLiftedBowl][i];
          const Extent e = Silhouette(kind, foot, size);
          highest = std::min(highest, e.top);
          // The top and bottom rows first (they only prune).
          const double top_row = std::abs(e.top - r.v0);
          const double bottom_row = foot_seen ? std::abs(e.bottom - (r.v1 + 1)) : std::max(0.0, r.v1 + 1 - e.bottom);
          ShapeFit* rival = kind == kLiftedCylinder ? &cylinder : kind >= kLiftedCube ? &cube : nullptr;
          if (top_row + bottom_row >= (rival ? std::min(rival->miss, best.miss + o_.tie_margin) : best.miss)) continue;
          // And its width and middle at a tenth, a quarter, half and three
          // quarters of its height (near the top a cube square to the line
          // of sight is as wide as it is lower down; a cylinder's top
          // narrows; a turned cube leans to one side). A middle off towards
          // an end that borders another region costs nothing.
          ConvexHull(projected_, hull_);
          // The top and a seen bottom to a fraction of a pixel: the outlines'
          // mean distance over the middle columns, where seen.
          double top_sum = 0, low_sum = 0;
          int top_n = 0, low_n = 0;
          for (const auto& [u, top, low] : columns_seen_) {
            const auto [a, b] = SpanAt(hull_, 0, u + 0.5);
            if (!(a <= b)) continue;
            if (top >= 0) top_sum += std::abs(a - top), ++top_n;
            if (low >= 0) low_sum += std::abs(b - (low + 1)), ++low_n;
          }
          double miss = (top_n > 0 ? top_sum / top_n : top_row) + (foot_seen && low_n > 0 ? low_sum / low_n : bottom_row);
          if (kind == kLiftedBowl) miss += o_.bowl_cost;
          for (double f : {0.1, 0.25, 0.5, 0.75}) {
            const size_t row = static_cast<size_t>(r.v0 + static_cast<int>(f * (r.v1 - r.v0)));
            const auto [lo, hi] = SpanAt(hull_, 1, row + 0.5);
            const double excess = (hi > lo ? hi - lo : 0) - row_width_[row];
            if (toward != 0 && hi > lo && row_width_[row] > 0) {  // past a seen end costs as narrower does
              const double past_first = std::max(0.0, row_first_[row] - lo),
                           past_last = std::max(0.0, hi - (row_last_[row] + 1));
              miss += o_.width_weight * (std::max(0.0, -excess) +
                                         (first_side || first_hidden_[row] ? o_.hidden_excess : 1) * past_first +
                                         (last_side || last_hidden_[row] ? o_.hidden_excess : 1) * past_last);
            } else {
              miss += o_.width_weight * (excess > 0 && side_hidden ? o_.hidden_excess * excess : std::abs(excess));
            }
            if (row_width_[row] == 0 || !(hi > lo)) continue;
            const double shift = 0.5 * (lo + hi) - 0.5 * (row_first_[row] + row_last_[row] + 1);
            if (!(shift < 0 ? first_hidden_[row] : last_hidden_[row])) miss += o_.shift_weight * std::abs(shift);
          }
          if (rival && miss < rival->miss) *rival = {miss, kind, size, foot};
          if (miss < best.miss) best = {miss, kind, size, foot};
        }
      // Nearer feet put every top lower still (the camera is above the objects' tops).
      if (highest - r.v0 > best.miss + o_.tie_margin) break;
    }
  }
  // A cube and a cylinder whose silhouettes fit about as well: shading
  // decides, where the view is low (from higher up their tops' outlines
  // tell them apart, and a bevelled cube's rounded edges shade round).
  auto low = [&] {
    const Eigen::Vector3d middle = Ray(0.5 * (r.u0 + r.u1), 0.5 * (r.v0 + r.v1));
    return -middle.z() < std::sin(o_.max_shading_sight * std::numbers::pi / 180) * middle.norm();
  };
  const bool flat_top = best.kind == kLiftedCylinder || best.kind >= kLiftedCube;
  if (flat_top && cylinder.miss < limit && cube.miss < limit && std::abs(cylinder.miss - cube.miss) < o_.tie_margin &&
      low()) {
    const int shading = ShadedRound(k, r);
    if (shading >= 0) best = shading ? cylinder : cube;
  }
  if (best.miss >= limit) best.miss = std::numeric_limits<double>::infinity();
  return best;
}

void Lifter::FitRegions() {
  // The max_regions largest regions are fitted (an image of more is not a
  // CLEVR scene: the others get no depth, and the time stays bounded).
  std::vector<size_t> largest(regions_.size());
  std::iota(largest.begin(), largest.end(), 0);
  const size_t fitted = std::min(largest.size(), o_.max_regions);
  std::partial_sort(largest.begin(), largest.begin() + static_cast<std::ptrdiff_t>(fitted), largest.end(),
                    [&](size_t a, size_t b) { return regions_[a].pixels > regions_[b].pixels; });
  fits_.assign(regions_.size(), ShapeFit());
  cut_from_.resize(regions_.size());
  std::iota(cut_from_.begin(), cut_from_.end(), 0);
  for (size_t i = 0; i < fitted; ++i) {
    const size_t k = largest[i];
    if (regions_[k].pixels >= o_.min_region) fits_[k] = Fit(static_cast<int>(k), regions_[k]);
  }
}

}  // namespace els
