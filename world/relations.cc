#include "world/relations.h"

#include <cmath>

#include "lang/lexicon.h"

namespace els {
namespace {

bool Along(const Object& a, const Object& b, double dx, double dy, double margin) {
  const Eigen::Vector3d d = a.box.center - b.box.center;
  return d.x() * dx + d.y() * dy > margin;
}

double Bottom(const Object& o) { return o.box.center.z() - o.box.half_extents.z(); }
double Top(const Object& o) { return o.box.center.z() + o.box.half_extents.z(); }

// Radius of the circle about the centre that holds the footprint.
double FootprintRadius(const Object& o) { return o.box.half_extents.head<2>().norm(); }
// Radius of the circle inside the footprint (a bowl's rim: its radius).
double InnerRadius(const Object& o) { return o.box.half_extents.head<2>().minCoeff(); }

}  // namespace

bool Holds(std::string_view relation, const Object& a, const Object& b, double margin) {
  if (const auto learned = LearnedRelation(relation); learned && learned->second)
    return Holds(learned->first, b, a, margin);
  const bool left = Along(a, b, -1, 0, margin), right = Along(a, b, 1, 0, margin);
  const bool front = Along(a, b, 0, -1, margin), behind = Along(a, b, 0, 1, margin);
  if (relation == "left") return left;
  if (relation == "right") return right;
  if (relation == "front") return front;
  if (relation == "behind") return behind;
  if (relation == "left-behind") return left && behind;
  if (relation == "right-behind") return right && behind;
  if (relation == "left-front") return left && front;
  if (relation == "right-front") return right && front;
  const double gap = (a.box.center - b.box.center).head<2>().norm();
  if (relation == "in") {
    if (b.shape != Shape::kBowl || a.shape == Shape::kBowl) return false;
    // How far a's footprint reaches from its centre: a cube's corners, a
    // round object's radius.
    const double reach = a.shape == Shape::kCube ? FootprintRadius(a) : InnerRadius(a);
    return gap + reach <= InnerRadius(b) + 1e-9 && Bottom(a) < Top(b);
  }
  if (relation == "on") {
    return std::abs(Bottom(a) - Top(b)) < 0.02 && gap < InnerRadius(a) + InnerRadius(b);
  }
  if (relation == "near") {
    return gap - InnerRadius(a) - InnerRadius(b) <= kNearGapM && !Holds("in", a, b) && !Holds("in", b, a) &&
           !Holds("on", a, b) && !Holds("on", b, a);
  }
  return false;
}

std::vector<std::string> RelationsBetween(const Scene& scene, size_t i, size_t j, double margin) {
  std::vector<std::string> names;
  for (const std::string& name : RelationNames())
    if (Holds(name, scene.object(i), scene.object(j), margin)) names.push_back(name);
  return names;
}

}  // namespace els
