// Contact sheets: several rendered views of a scene in one labelled image.
#pragma once

#include <string>
#include <vector>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"
#include "vision/image_header.h"
#include "world/scene.h"

namespace els {

/// Camera distance at which a view of `scene` frames all of its objects
/// (with a margin), and the point it looks at: the centre of the objects'
/// footprint on the ground, or the origin for an empty scene.
struct Framing {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance_m = 0;
};
Framing FrameScene(const Scene& scene, double aspect);
/// The same for the occupied voxels of a feature map.
Framing FrameMap(const FeatureMap& map, double aspect);

/// Draws the segment a-b (world points) as seen by `camera`, `width_px`
/// wide, in `rgb`; skipped when an end is behind the camera.
void DrawSegment(ImageRgb8& image, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, const Camera& camera,
                 const Eigen::Vector3i& rgb, int width_px);
/// Draws the twelve edges of `box` as seen by `camera` (edges behind the
/// camera are skipped), two pixels wide, in `rgb`.
void DrawBox(ImageRgb8& image, const Box& box, const Camera& camera, const Eigen::Vector3i& rgb);

/// The most views a contact sheet holds.
inline constexpr int kMaxSheetViews = 64;

/// The size of a sheet of `n` tiles of `tile`: a grid of ceil(sqrt(n))
/// columns and as many rows as it takes.
ImageExtent SheetExtent(int n, ImageExtent tile);

/// `image` at width x height, each pixel the nearest of the original's.
ImageRgb8 ScaledNearest(const ImageRgb8& image, int width, int height);

/// Tiles of equal size laid out as SheetExtent says, each with its label
/// written in its top-left corner (OpenCV).
StatusOr<ImageRgb8> ContactSheet(const std::vector<ImageRgb8>& tiles, const std::vector<std::string>& labels);

}  // namespace els
