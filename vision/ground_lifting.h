// Lifting one colour image without depth ("load rgb"): the known camera and
// the ground plane, on which every object rests (z = 0).
//
// Stages, each in its file of vision/lifting/ (whose first lines say how it
// decides), run in this order:
//   ground.cc      ground seeded by each row's median colour and grown into
//                  like neighbours, not up a step along an edge; its depth
//                  is where each ray meets z = 0;
//   regions.cc     the other pixels into regions of like colour or
//                  chromaticity; highlights joined; shadows a hued region
//                  took in given back to the ground;
//   shape_fit.cc   each region taken for one of CLEVR's solids standing on
//                  the ground (an upright cylinder, a sphere, a cube turned in
//                  7.5 degree steps, a bowl; 0.7 or 1.4 wide), whichever
//                  silhouette best matches its outline, allowing for hidden
//                  feet and sides; shading tells a cube from a cylinder seen
//                  from low;
//   camouflage.cc  a gray object whose sides the gray ground took;
//   cuts.cc        touching objects of one colour cut or peeled apart;
//   joins.cc       a metal object's lit top and shaded side joined; an
//                  object's face of the ground's colour taken back;
//   surface.cc     each pixel's depth on its shape.
// The tuned numbers are LiftingOptions (vision/lifting/options.h).
//
// The result is a depth image for FeatureMap::Fuse, and, in `guessed`, the
// pixels whose depth is a guess: the objects' (the ground's is exact); in
// `solids`, each object's whole shape, scored by its region's size and its
// fit's miss, which the fusion marks as its hidden inside where the view saw
// none of it, and which a map of such views alone proposes as its objects.
// Deterministic; thread-safe.
#pragma once

#include <vector>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "vision/lifting/options.h"

namespace els {

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera, ImageMask* guessed = nullptr,
                           std::vector<Solid>* solids = nullptr, const LiftingOptions& options = {});

/// DepthFromGround fused into `map`, the object pixels as guesses, the
/// shapes whole ("load rgb"); returns the lifted depth. An image wider than
/// options.max_width is first subsampled by the smallest whole factor that
/// makes it so (the pixel nearest each block's middle; the pixel options
/// were set on 320x240 images, CLEVR's own are 480x320), and the depth
/// returned is the subsampled image's.
StatusOr<ImageDepth> FuseFromGround(FeatureMap& map, const ImageRgb8& rgb, const Camera& camera,
                                    const LiftingOptions& options = {});

}  // namespace els
