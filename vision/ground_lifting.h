// Lifting one colour image without depth ("load rgb"): the known camera and
// the ground plane, on which every object rests (z = 0).
//
// A pixel whose colour departs from the ground's is an object's (the
// ground's colour is each row's median: objects cover less than half of a
// row). A ground pixel's depth is where its ray meets z = 0. An object
// pixel is taken to lie on the object standing where it meets the ground
// below it in the image (the nearest ground pixel below it in its column):
// on the upright face through that point, facing the camera, up to the
// object's height, then on its top. The height is CLEVR's prior, as tall as
// wide: the widest run of object pixels so far up the column, at the
// contact's distance (at most 1.5).
// Rays that meet no ground, and object pixels with no ground below them,
// get no depth. The result is a depth image for
// FeatureMap::Fuse. Deterministic; thread-safe.
#pragma once

#include "vision/camera.h"
#include "vision/image.h"

namespace els {

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera);

}  // namespace els
