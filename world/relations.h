// The rule that decides which spatial relations hold between two objects.
//
// Directions are the reference viewer's (left = -x, behind = +y). "a is left
// of b" holds when a's centre is more than `margin_m` further along -x than
// b's (CLEVR uses a projection above 0.2 on the reference direction); the
// diagonals need both of their directions. "a in b" holds when b is a bowl, a
// is not, a's footprint fits inside b's rim and a's bottom is below b's rim.
// "a on b" holds when a rests on b's top (bottoms and tops within 2 cm) and
// their footprints overlap; "a under b" is "b on a". "a near b" (near, next
// to, beside, close to) holds when the gap between their footprints (the
// centres' distance on the ground less both inner radii) is at most
// kNearGapM, about a small object's width, and neither is in or on the
// other. Names are lang's canonical relation names.
// Pure functions; thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "world/scene.h"

namespace els {

inline constexpr double kRelationMargin = 0.2;  // metres, as CLEVR's
inline constexpr double kNearGapM = 0.7;

/// Whether `relation` holds for a (subject) and b (object). False for names
/// that are not relations.
bool Holds(std::string_view relation, const Object& a, const Object& b, double margin_m = kRelationMargin);

/// Every relation that holds from scene object i to object j (i != j), in
/// canonical order.
std::vector<std::string> RelationsBetween(const Scene& scene, size_t i, size_t j,
                                          double margin_m = kRelationMargin);

}  // namespace els
