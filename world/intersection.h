// Exact intersection of oriented boxes, computed with CGAL.
//
// Two boxes interpenetrate when their interiors share a point: boxes that only
// touch (a face on a face, as objects side by side on the ground) do not. The
// test solves a linear program for the deepest point of the intersection in
// exact arithmetic; a depth under 1e-9 m counts as touching, since box planes
// come from rounded cosines. An exact test costs some 100 us, so each
// function first culls with bounding spheres and separating axes (well under
// a microsecond) and runs CGAL only for boxes that may overlap. Thread-safe.
#pragma once

#include "world/box.h"

namespace els {

/// Depth in metres of the deepest point of a ∩ b: the radius of the largest
/// ball inside both boxes, 0 when they are disjoint or only touch.
double PenetrationDepth(const Box& a, const Box& b);

/// True when the interiors of `a` and `b` overlap.
bool Interpenetrate(const Box& a, const Box& b);

/// Volume of a ∩ b in cubic metres (0 when they do not interpenetrate).
double IntersectionVolume(const Box& a, const Box& b);

/// Intersection over union of the two volumes, in [0, 1].
double Iou3d(const Box& a, const Box& b);

/// Iou3d(a, b) > threshold, deciding most pairs by a cheap upper bound on the
/// intersection volume; the exact volume only when the bound cannot.
bool IouAbove(const Box& a, const Box& b, double threshold);

}  // namespace els
