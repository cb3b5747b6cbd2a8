#include "world/intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <optional>

namespace els {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Lp = CGAL::Quadratic_program<double>;

constexpr double kTouchingDepth = 1e-9;

// A box as six half-spaces n . p <= d with unit outward normals n.
struct HalfSpace {
  Eigen::Vector3d n;
  double d;
};

std::array<HalfSpace, 6> HalfSpaces(const Box& box) {
  const std::array<Eigen::Vector3d, 3> axes = {box.AxisX(), box.AxisY(), Eigen::Vector3d::UnitZ()};
  std::array<HalfSpace, 6> planes;
  for (int k = 0; k < 3; ++k) {
    const double c = axes[k].dot(box.center);
    planes[2 * k] = {axes[k], c + box.half_extents[k]};
    planes[2 * k + 1] = {-axes[k], -c + box.half_extents[k]};
  }
  return planes;
}

// A box's footprint axes, computed once per test.
struct Frame {
  Eigen::Vector3d x, y;
  explicit Frame(const Box& box) : x(box.AxisX()), y(box.AxisY()) {}
  double Reach(const Box& box, const Eigen::Vector3d& axis) const {
    return std::abs(x.dot(axis)) * box.half_extents.x() + std::abs(y.dot(axis)) * box.half_extents.y() +
           std::abs(axis.z()) * box.half_extents.z();
  }
};

// The separating-axis test, a cheap cull before the exact program. For boxes
// that turn only about z the candidate axes are z and the four footprint
// axes (every edge cross product is one of them). The deepest ball fits in
// the overlap along any axis, so an overlap under twice kTouchingDepth means
// the exact test would report touching at most.
bool Separated(const Box& a, const Box& b) {
  const double reach = a.BoundingRadius() + b.BoundingRadius();
  const Eigen::Vector3d d = a.center - b.center;
  if (d.squaredNorm() >= reach * reach) return true;
  const Frame fa(a), fb(b);
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(Eigen::Vector3d::UnitZ()), fa.x, fa.y, fb.x, fb.y})
    if (fa.Reach(a, axis) + fb.Reach(b, axis) - std::abs(d.dot(axis)) <= 2 * kTouchingDepth) return true;
  return false;
}

// The overlap of two footprints (convex quadrilaterals on the ground), in
// doubles: a's rectangle clipped by b's four edges (Sutherland-Hodgman).
struct Overlap2d {
  double area = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // of the vertices
  double inradius_bound = 0;  // least distance from the centroid to an edge
};

Overlap2d FootprintOverlap(const Box& a, const Box& b) {
  std::array<Eigen::Vector2d, 16> buffers[2];
  int count = 4;
  const std::array<Eigen::Vector3d, 8> corners = a.Corners();
  const int order[4] = {0, 1, 3, 2};  // counter-clockwise in the box frame
  for (int k = 0; k < 4; ++k) buffers[0][k] = corners[order[k]].head<2>();
  const Eigen::Vector2d bx = b.AxisX().head<2>(), by = b.AxisY().head<2>(), c = b.center.head<2>();
  const std::array<std::pair<Eigen::Vector2d, double>, 4> edges = {{{bx, b.half_extents.x()}, {-bx, b.half_extents.x()},
                                                                     {by, b.half_extents.y()}, {-by, b.half_extents.y()}}};
  int from = 0;
  for (const auto& [n, h] : edges) {
    const auto& in = buffers[from];
    auto& out = buffers[1 - from];
    int kept = 0;
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d& p = in[i];
      const Eigen::Vector2d& q = in[(i + 1) % count];
      const double sp = n.dot(p - c) - h, sq = n.dot(q - c) - h;  // <= 0 inside
      if (sp <= 0) out[kept++] = p;
      if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) out[kept++] = p + (q - p) * (sp / (sp - sq));
    }
    count = kept;
    from = 1 - from;
    if (count < 3) return {};
  }
  const auto& poly = buffers[from];
  Overlap2d result;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % count];
    result.area += p.x() * q.y() - q.x() * p.y();
    result.centroid += p / count;
  }
  result.area = std::abs(result.area) / 2;
  result.inradius_bound = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % count] - poly[i];
    const double length = e.norm();
    if (length < 1e-12) continue;
    const double distance = std::abs(e.x() * (result.centroid.y() - poly[i].y()) - e.y() * (result.centroid.x() - poly[i].x())) / length;
    result.inradius_bound = std::min(result.inradius_bound, distance);
  }
  return result;
}

struct Deepest {
  Eigen::Vector3d point;
  double depth;
};

// The Chebyshev centre of the twelve half-spaces: maximise t subject to
// n.p + t <= d, solved exactly by CGAL's linear-programming solver.
std::optional<Deepest> DeepestPoint(const Box& a, const Box& b) {
  if (Separated(a, b)) return std::nullopt;
  // Variables p = (x, y, z) free, t >= 0; objective: minimise -t.
  Lp lp(CGAL::SMALLER, false, 0, false, 0);
  lp.set_l(3, true, 0);
  lp.set_c(3, -1);
  int row = 0;
  for (const Box* box : {&a, &b}) {
    for (const HalfSpace& h : HalfSpaces(*box)) {
      for (int k = 0; k < 3; ++k) lp.set_a(k, row, h.n[k]);
      lp.set_a(3, row, 1);
      lp.set_b(row, h.d);
      ++row;
    }
  }
  const CGAL::Quadratic_program_solution<CGAL::Gmpzf> solution =
      CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal()) return std::nullopt;  // infeasible: disjoint
  std::array<double, 4> v{};
  auto it = solution.variable_values_begin();
  for (int k = 0; k < 4; ++k, ++it) v[k] = CGAL::to_double(*it);
  return Deepest{{v[0], v[1], v[2]}, v[3]};
}

}  // namespace

double PenetrationDepth(const Box& a, const Box& b) {
  std::optional<Deepest> deepest = DeepestPoint(a, b);
  return deepest && deepest->depth > kTouchingDepth ? deepest->depth : 0.0;
}

bool Interpenetrate(const Box& a, const Box& b) { return PenetrationDepth(a, b) > 0; }

double IntersectionVolume(const Box& a, const Box& b) {
  if (Separated(a, b)) return 0.0;
  // The hull needs a point strictly inside: the footprint overlap's centroid
  // when the overlap is comfortably thick, else the exact deepest point.
  const Overlap2d overlap = FootprintOverlap(a, b);
  const double z_low = std::max(a.center.z() - a.half_extents.z(), b.center.z() - b.half_extents.z());
  const double z_high = std::min(a.center.z() + a.half_extents.z(), b.center.z() + b.half_extents.z());
  Eigen::Vector3d inside(overlap.centroid.x(), overlap.centroid.y(), (z_low + z_high) / 2);
  if (overlap.inradius_bound < 1e-6 || z_high - z_low < 1e-6) {
    std::optional<Deepest> deepest = DeepestPoint(a, b);
    if (!deepest || deepest->depth <= kTouchingDepth) return 0.0;
    inside = deepest->point;
  }
  std::vector<Kernel::Plane_3> planes;
  for (const Box* box : {&a, &b}) {
    for (const HalfSpace& h : HalfSpaces(*box)) planes.emplace_back(h.n.x(), h.n.y(), h.n.z(), -h.d);
  }
  CGAL::Surface_mesh<Kernel::Point_3> hull;
  CGAL::halfspace_intersection_3(planes.begin(), planes.end(), hull,
                                 boost::make_optional(Kernel::Point_3(inside.x(), inside.y(), inside.z())));
  // The volume by the divergence theorem over fans of the hull's faces
  // (CGAL's face triangulation crashed on some pairs of boxes on the ground).
  double six_volume = 0;
  for (const auto face : hull.faces()) {
    int k = 0;
    Eigen::Vector3d first, previous;
    for (const auto vertex : CGAL::vertices_around_face(hull.halfedge(face), hull)) {
      const Kernel::Point_3& q = hull.point(vertex);
      const Eigen::Vector3d p = Eigen::Vector3d(q.x(), q.y(), q.z()) - inside;
      if (k == 0) first = p;
      else if (k >= 2) six_volume += first.dot(previous.cross(p));
      previous = p;
      ++k;
    }
  }
  return std::abs(six_volume) / 6;
}

bool IouAbove(const Box& a, const Box& b, double threshold) {
  if (Separated(a, b)) return false;
  // Most pairs are far from the threshold: decide those by the footprint
  // overlap computed in doubles, and the rest by CGAL's exact volume.
  const double z = std::min({a.half_extents.z() + b.half_extents.z() - std::abs(a.center.z() - b.center.z()),
                             2 * a.half_extents.z(), 2 * b.half_extents.z()});
  const double approx = FootprintOverlap(a, b).area * z;
  if (approx / (a.Volume() + b.Volume() - approx) < threshold - 1e-6) return false;
  return Iou3d(a, b) > threshold;
}

double Iou3d(const Box& a, const Box& b) {
  const double inter = IntersectionVolume(a, b);
  if (inter <= 0) return 0.0;
  return inter / (a.Volume() + b.Volume() - inter);
}

}  // namespace els
