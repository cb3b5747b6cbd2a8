// Internal to vision/: the colour lifting's state and its stages, one file
// each, run in order by DepthFromGround (vision/ground_lifting.h, whose
// header says what each stage does). Tests drive the stages one by one.
// Image coordinates are edges': pixel (u, v) covers [u, u + 1) x [v, v + 1).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <vector>

#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "vision/lifting/options.h"

namespace els {

// The pixel helpers are inline: every stage calls them once a pixel or more.

/// The brightness at (u, v): r + g + b (0..765).
inline int Brightness(const ImageRgb8& rgb, int u, int v) { return rgb.at(u, v, 0) + rgb.at(u, v, 1) + rgb.at(u, v, 2); }
/// A chromaticity: the r and g shares of r + g + b.
using Chroma = std::array<double, 2>;
/// How far apart the colours at (u, v) and (u2, v2) are, summed over the channels.
inline int Difference(const ImageRgb8& rgb, int u, int v, int u2, int v2) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d += std::abs(rgb.at(u, v, c) - rgb.at(u2, v2, c));
  return d;
}
/// The chromaticity at (u, v).
inline Chroma ChromaAt(const ImageRgb8& rgb, int u, int v) {
  const int sum = Brightness(rgb, u, v);
  if (sum == 0) return {1.0 / 3, 1.0 / 3};
  return {rgb.at(u, v, 0) / static_cast<double>(sum), rgb.at(u, v, 1) / static_cast<double>(sum)};
}
/// The chromaticity at (u, v) less gray's.
inline Eigen::Vector2d TintAt(const ImageRgb8& rgb, int u, int v) {
  const Chroma c = ChromaAt(rgb, u, v);
  return {c[0] - 1.0 / 3, c[1] - 1.0 / 3};
}

/// The convex hull of `p` (Andrew's monotone chain), counter-clockwise; `p` is reordered.
void ConvexHull(std::vector<Eigen::Vector2d>& p, std::vector<Eigen::Vector2d>& hull);
/// Where a convex polygon crosses the line on which coordinate `axis` (0: the
/// image column, 1: the row) is `at`: the other coordinate's [lo, hi], empty if
/// lo > hi. Inline: the fits call it in their innermost loop.
inline std::pair<double, double> SpanAt(const std::vector<Eigen::Vector2d>& hull, int axis, double at) {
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


/// A region's pixel count and bounds.
struct Region {
  int pixels = 0;
  int u0 = std::numeric_limits<int>::max(), u1 = -1, v0 = std::numeric_limits<int>::max(), v1 = -1;
  void Extend(int u, int v);
};

/// The image extent of a silhouette: rows and columns.
struct Extent {
  double top, bottom, left, right;
};

/// CLEVR's solids as the lifting fits them; kCube + i is a cube turned i
/// steps from the line of sight.
enum LiftedKind { kLiftedCylinder, kLiftedSphere, kLiftedBowl, kLiftedCube };

/// The best shape for a region.
struct ShapeFit {
  double miss = std::numeric_limits<double>::infinity();  // image rows and columns
  int kind = kLiftedCylinder;
  double size = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // its foot on the ground
};

inline constexpr double kLiftedSizes[] = {0.7, 1.4};  // CLEVR's two widths (and heights; a bowl's is half)

class Lifter {
 public:
  Lifter(const ImageRgb8& rgb, const Camera& camera, const LiftingOptions& options);

  // The stages, in order.
  void FindGround();         // ground.cc: seeds, growth, the ground's depth
  void MakeRegions();        // regions.cc: object pixels into regions; shadows trimmed; `guessed`
  void FitRegions();         // shape_fit.cc: each of the largest regions' best shape
  void FindCamouflaged();    // camouflage.cc: gray objects whose sides the ground took
  void CutTouching();        // cuts.cc: regions of objects that touch, cut or peeled apart
  void JoinParts();          // joins.cc: one object's two regions joined; faces taken for ground
  void FillDepth(std::vector<Solid>* solids);  // surface.cc: each pixel's depth on its shape; the solids

  // State, for the stages and their tests.
  const ImageDepth& depth() const { return depth_; }
  const ImageMask& guessed() const { return guessed_; }
  /// Region of each pixel (v * width + u), -1 for none.
  const std::vector<int>& labels() const { return label_; }
  const std::vector<Region>& regions() const { return regions_; }
  const std::vector<ShapeFit>& fits() const { return fits_; }
  bool IsGround(int u, int v) const { return label_[Index(u, v)] < 0 && depth_.at(u, v) > 0; }  // no depth: none seen
  /// The best fit of region k missing by less than `limit` (else a miss of
  /// infinity). Camouflaged: the ground may hide its foot and its rows' ends.
  ShapeFit Fit(int k, const Region& r, double limit = std::numeric_limits<double>::infinity(), bool camouflaged = false);

 private:
  size_t Index(int u, int v) const { return static_cast<size_t>(v) * w_ + u; }
  int kinds() const { return kLiftedCube + o_.cube_yaws; }
  bool LikeChroma(const Chroma& a, const Chroma& b) const;
  /// The ray of pixel (u, v) in world axes, scaled to unit depth along the optical axis.
  Eigen::Vector3d Ray(double u, double v) const;
  /// Where a ray going down (d.z() < 0) meets the ground.
  Eigen::Vector3d OnGround(const Eigen::Vector3d& d) const;
  double GroundDepth(int u, int v) const;
  bool GroundBelow(int u, int v) const { return v + 1 < h_ && IsGround(u, v + 1); }
  std::vector<Eigen::Vector2d> MeanTints(size_t regions) const;
  /// Ground pixel i becomes an object's (the caller sets its label): it has a
  /// depth only where the shape's surface is.
  void MakeObject(size_t i);
  /// Region k again, within the rows and columns of `within`.
  Region Measure(int k, const Region& within) const;
  /// Region k's lowest row in column u, or r.v0 - 1.
  int Lowest(int k, const Region& r, int u) const;
  bool SeenFoot(int k, const Region& r) const;
  int ShadedRound(int k, const Region& r);
  double CubeYaw(int kind, const Eigen::Vector3d& foot);
  Extent Silhouette(int kind, const Eigen::Vector3d& foot, double size, bool top_only = false);
  double TopCentreRow(const Eigen::Vector3d& foot, double size) const;
  /// The columns of row v whose pixel centres `polygon` holds; empty if first > last.
  std::pair<int, int> Columns(const std::vector<Eigen::Vector2d>& polygon, int v) const;
  bool Cover(int k, const Region& r);
  void Peel(const Region& whole, int from, int to);

  const ImageRgb8& rgb_;
  const Camera& camera_;
  const LiftingOptions o_;
  const int w_, h_;
  const size_t n_;
  const Eigen::Matrix3d R_;
  const Eigen::Vector3d origin_;
  const double cu_, cv_;  // K's centre in edges' coordinates (OpenCV's puts a pixel's centre at whole ones)

  ImageDepth depth_;
  ImageMask guessed_;
  std::vector<uint8_t> object_;      // 1: not ground
  std::vector<Chroma> row_chroma_;   // the ground's chromaticity in each row
  std::vector<int> row_brightness_;  // and its brightness (the row's median colour's)
  std::vector<int> label_;
  std::vector<Region> regions_;
  std::vector<ShapeFit> fits_;
  std::vector<size_t> cut_from_;     // the region a part was cut from
  std::vector<int> queue_;

  // Scratch of the fits, kept to spare allocations.
  std::array<Eigen::Vector2d, 16> circle_;
  std::vector<Eigen::Vector2d> projected_, hull_, face_hull_, cover_hull_;
  Eigen::Vector2d sight_foot_{std::numeric_limits<double>::quiet_NaN(), 0};
  double sight_ = 0;
  std::vector<int> row_width_, row_first_, row_last_;
  std::vector<uint8_t> first_hidden_, last_hidden_;
  std::vector<double> profile_;
  std::vector<std::array<int, 3>> columns_seen_;  // (u, top or -1, bottom or -1)
  std::vector<int> ground_before_, region_before_;
  std::vector<int> piece_, largest_piece_;
  std::vector<std::vector<int>> other_pieces_;
};

inline bool Lifter::LikeChroma(const Chroma& a, const Chroma& b) const {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) <= o_.chroma_tolerance;
}

inline Eigen::Vector3d Lifter::Ray(double u, double v) const {
  return Eigen::Vector3d(R_ * Eigen::Vector3d((u + 0.5 - cu_) / camera_.fx, (v + 0.5 - cv_) / camera_.fy, 1));
}

inline Eigen::Vector3d Lifter::OnGround(const Eigen::Vector3d& d) const {
  return Eigen::Vector3d(origin_ + (-origin_.z() / d.z()) * d);
}

inline double Lifter::GroundDepth(int u, int v) const {
  const Eigen::Vector3d r = Ray(u, v);
  return r.z() < -1e-9 ? -origin_.z() / r.z() : 0.0;
}

}  // namespace els
