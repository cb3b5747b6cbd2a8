// Lifting one colour image without depth ("load rgb"): the known camera and
// the ground plane, on which every object rests (z = 0).
//
// The ground is seeded by the pixels near their row's median colour (objects
// cover less than half of a row) and grows into neighbours of a like colour and
// of the ground's chromaticity, so soft shadows and light falling off stay
// ground, but not up a step that runs along an edge (the pixels either side
// of it differ by more than the image's noise allows), onto a blend of the
// ground and a brighter face; the rest are objects'. A ground pixel's depth is where its ray meets
// z = 0. Object pixels are split into regions of like colour or chromaticity
// (highlights join the region they border most; a hued region's pixels of the
// ground's chromaticity that reach the ground through each other, a shadow
// chained to it through a soft edge, are ground again, unless they are over 15%
// of it and some as bright as the ground), and each region is taken for one
// object standing on the ground, of one of CLEVR's two sizes (as wide as tall:
// 0.7 or 1.4): an upright cylinder, a sphere, or a cube turned from the line of
// sight in steps of 7.5 degrees (or a bowl, a hemisphere rim up as tall as
// half its width, where its foot and one side at least are seen, its feet
// tried as far behind a hidden side as its width needs; its miss counts 0.75
// more, as from above it has nearly a sphere's outline), whichever silhouette,
// standing where (each foot below the column that puts its outline's middle,
// which leans out from the image's centre seen from above, in the region's
// middle), best matches the region's top and bottom (the outlines'
// mean distance over the middle columns, to a fraction of a pixel) and its
// widths and middles at four heights (when a nearer object hides its foot,
// bordering more of its columns' lowest pixels than the ground does, a bottom
// at least as low; when another region borders a fifth of its rows' ends, so
// may hide a side, wider costs a quarter of narrower, and a middle off towards
// such an end costs nothing; when it borders them on one side only, reaching
// past the other end, where the ground is seen, costs as narrower does, and
// feet are also tried below columns shifted towards that side, the middle half
// the region's height from its other end at most); a cube and a cylinder that fit
// within a pixel of each other, seen from under 30 degrees, are told apart by
// the shading across the side (flat faces or a smooth curve). A gray region
// brighter than the ground that fits badly may be the top of a gray
// object whose side the ground grew over: if a shape fits it better where the
// ground may hide its foot and sides, and the colour steps along its
// silhouette's outline show an edge (or the region is that shape's whole top
// face), the ground in that silhouette is its. A
// region that fits badly (touching objects of one colour, or a metal one
// mirroring its neighbour) is cut where its outline jumps or across a line
// where most of it steps in colour (a nearer object's edge), if its parts fit
// better, or along the silhouette that covers most of it and little ground (a
// nearer object), if that part alone fits better (each piece of 40 pixels or
// more left outside it is a part of its own). Two bordering regions of one hue
// (a metal object's lit top and shaded side), not parts of one cut, are joined
// if one shape fits them together better than each alone. Ground that no step
// of a like colour joins to the rest of the ground (an object's face of the
// gray the ground has elsewhere in its row, seeded there) joins the region it
// borders most if that one then fits better. Each pixel gets the depth of its
// shape's surface along its ray; one whose ray misses the shape (a shadow or a
// neighbour taken into the region) gets none, nor do rays that meet no ground.
// The result is a depth image for FeatureMap::Fuse, and, in `guessed`, the
// pixels whose depth is a guess: the objects' (the ground's is exact); in
// `solids`, each object's whole shape, scored pixels / (pixels + 100) /
// (1 + miss / 10) by its region's size and its fit's miss (image rows and
// columns), which the fusion marks as its hidden inside where the view saw
// none of it (also where a nearer object hides it), and which a map of such
// views alone proposes as its objects.
// Deterministic; thread-safe.
#pragma once

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"

namespace els {

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera, ImageMask* guessed = nullptr,
                           std::vector<Solid>* solids = nullptr);

/// DepthFromGround fused into `map`, the object pixels as guesses, the
/// shapes whole ("load rgb"); returns the lifted depth. An image wider than
/// 480 pixels is first subsampled by the smallest whole factor that makes it
/// so (the pixel nearest each block's middle; the rules' pixel constants were
/// set on 320x240 images, CLEVR's own are 480x320), and the depth returned is
/// the subsampled image's.
StatusOr<ImageDepth> FuseFromGround(FeatureMap& map, const ImageRgb8& rgb, const Camera& camera);

}  // namespace els
