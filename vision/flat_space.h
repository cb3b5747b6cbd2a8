// The paper's 2D baseline: imagination and affordability in the image of one
// reference view instead of in 3D.
//
// The reference view looks from azimuth 0 (the reference viewer, along +y)
// and elevation 30 degrees at the origin from 12 m, with CLEVR's field of
// view. An object's flat box is the bounding rectangle of its box's eight
// projected corners, written as a Box with z = 0 and yaw 0: centre (x, y)
// and half-extents in metres of the image plane at the origin's depth, x to
// the right and y up the image. The 2D where and size models are the same
// models as in 3D (world/where_model.h, world/size_model.h) trained on these
// flat boxes, with relations labelled by the 3D rule. A flat canvas draws
// each object's flat size from the 2D size model and its offset from the 2D
// G_S, re-sampled while two rectangles overlap by a 2D IoU above 0.1, and is
// checked with the 2D D_S. It cannot tell occlusion from interpenetration,
// which is what the comparison measures. "in" and "on" are not learned here.
#pragma once

#include <vector>

#include "lang/dependency_tree.h"
#include "vision/camera.h"
#include "world/affordance.h"
#include "world/scene.h"
#include "world/size_model.h"
#include "world/where_model.h"

namespace els {

Camera ReferenceCamera();

/// Where a world point appears in the reference view, in the flat boxes' units.
Eigen::Vector2d FlatPoint(const Eigen::Vector3d& p_W);
/// The flat box of `box` in the reference view.
Box FlatBox(const Box& box);
/// The scene with every box replaced by its flat box.
Scene FlatScene(const Scene& scene);
/// PairExamples(scene) with flat boxes: the labels stay those of 3D.
std::vector<WhereExample> FlatPairExamples(const Scene& scene);

/// A rectangle in `camera`'s image (pixels, as ImageRect gives) in the flat
/// boxes' units: metres of the image plane 12 m from the camera, y up. The
/// 2D grounding baseline compares these with the 2D D_S.
Box FlatFromPixels(const Box& rect, const Camera& camera);

/// Intersection over union of two flat boxes' rectangles.
double Iou2d(const Box& a, const Box& b);

/// A flat canvas of a description (object k is the tree's object k).
StatusOr<Scene> ImagineFlat(const DependencyTree& tree, const WhereModel& where, const SizeModel& sizes, uint64_t seed);

/// Flat canvases checked with the 2D D_S, for Afford().
CanvasSpace Space2d(const WhereModel& where, const SizeModel& sizes, double min_probability);

}  // namespace els
