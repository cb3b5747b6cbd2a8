#include "world/intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Convex_hull_3/dual/halfspace_intersection_3.h>

#include <array>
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

bool FarApart(const Box& a, const Box& b) {
  const double reach = a.BoundingRadius() + b.BoundingRadius();
  return (a.center - b.center).squaredNorm() >= reach * reach;
}

struct Deepest {
  Eigen::Vector3d point;
  double depth;
};

// The Chebyshev centre of the twelve half-spaces: maximise t subject to
// n.p + t <= d, solved exactly by CGAL's linear-programming solver.
std::optional<Deepest> DeepestPoint(const Box& a, const Box& b) {
  if (FarApart(a, b)) return std::nullopt;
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
  std::optional<Deepest> deepest = DeepestPoint(a, b);
  if (!deepest || deepest->depth <= kTouchingDepth) return 0.0;
  std::vector<Kernel::Plane_3> planes;
  for (const Box* box : {&a, &b}) {
    for (const HalfSpace& h : HalfSpaces(*box)) planes.emplace_back(h.n.x(), h.n.y(), h.n.z(), -h.d);
  }
  const Eigen::Vector3d& p = deepest->point;
  CGAL::Surface_mesh<Kernel::Point_3> hull;
  CGAL::halfspace_intersection_3(planes.begin(), planes.end(), hull,
                                 boost::make_optional(Kernel::Point_3(p.x(), p.y(), p.z())));
  CGAL::Polygon_mesh_processing::triangulate_faces(hull);  // volume() needs triangles
  return CGAL::to_double(CGAL::Polygon_mesh_processing::volume(hull));
}

double Iou3d(const Box& a, const Box& b) {
  const double inter = IntersectionVolume(a, b);
  if (inter <= 0) return 0.0;
  return inter / (a.Volume() + b.Volume() - inter);
}

}  // namespace els
