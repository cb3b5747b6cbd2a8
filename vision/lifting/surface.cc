// Each region's pixels get the depth of its shape's surface along their rays
// (none where the ray misses it: a shadow or a neighbour taken into the
// region); each fitted shape becomes a solid, scored by its region's size
// and its fit's miss.
#include <cmath>

#include "vision/lifting/lifter.h"

namespace els {

void Lifter::FillDepth(std::vector<Solid>* solids) {
  for (size_t k = 0; k < regions_.size(); ++k) {
    const Region& r = regions_[k];
    if (!std::isfinite(fits_[k].miss)) continue;
    const int kind = fits_[k].kind;
    const double size = fits_[k].size;
    const Eigen::Vector3d centre = fits_[k].centre;
    const double radius = size / 2;
    const Eigen::Vector3d o = origin_ - centre;
    const double yaw = kind >= kLiftedCube ? CubeYaw(kind, centre) : 0, cos_yaw = std::cos(yaw), sin_yaw = std::sin(yaw);
    const double half_height = (kind == kLiftedBowl ? size / 2 : size) / 2;
    if (solids != nullptr)
      solids->push_back({kind == kLiftedCylinder ? Shape::kCylinder
                         : kind == kLiftedSphere ? Shape::kSphere
                         : kind == kLiftedBowl   ? Shape::kBowl
                                                 : Shape::kCube,
                         Box{centre + Eigen::Vector3d(0, 0, half_height), Eigen::Vector3d(radius, radius, half_height), yaw},
                         r.pixels / (r.pixels + o_.score_pixels) / (1 + fits_[k].miss / o_.score_miss)});
    for (int v = r.v0; v <= r.v1; ++v)
      for (int u = r.u0; u <= r.u1; ++u) {
        if (label_[Index(u, v)] != static_cast<int>(k)) continue;
        const Eigen::Vector3d d = Ray(u, v);
        double t = -1;  // where the ray meets the shape, in depth along the optical axis
        if (kind >= kLiftedCube) {  // the slabs of the cube, in its own axes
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
        } else if (kind == kLiftedSphere || kind == kLiftedBowl) {  // |o - (0, 0, radius) + t d| = radius
          const Eigen::Vector3d q = o - Eigen::Vector3d(0, 0, radius);
          const double a = d.squaredNorm(), b = q.dot(d), c = q.squaredNorm() - radius * radius;
          if (b * b - a * c >= 0) {
            const double root = std::sqrt(b * b - a * c);
            t = (-b - root) / a;
            // A bowl's outside below the rim; else, over the rim, its inside.
            if (kind == kLiftedBowl && q.z() + t * d.z() > 0) t = (-b + root) / a;
            if (kind == kLiftedBowl && q.z() + t * d.z() > 0) t = -1;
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
        if (t > 0) depth_.at(u, v) = static_cast<float>(t);
      }
  }
}

}  // namespace els
