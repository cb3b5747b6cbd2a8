#include "vision/ground_lifting.h"

#include "vision/lifting/lifter.h"

namespace els {

ImageDepth DepthFromGround(const ImageRgb8& rgb, const Camera& camera, ImageMask* guessed, std::vector<Solid>* solids,
                           const LiftingOptions& options) {
  if (solids != nullptr) solids->clear();
  Lifter lifter(rgb, camera, options);
  lifter.FindGround();
  lifter.MakeRegions();
  lifter.FitRegions();
  lifter.FindCamouflaged();
  lifter.CutTouching();
  lifter.JoinParts();
  lifter.FillDepth(solids);
  if (guessed != nullptr) *guessed = lifter.guessed();
  return lifter.depth();
}

StatusOr<ImageDepth> FuseFromGround(FeatureMap& map, const ImageRgb8& rgb, const Camera& camera,
                                    const LiftingOptions& options) {
  const int factor = (rgb.width + options.max_width - 1) / options.max_width;
  if (factor > 1) {  // pixel (u, v) is the one nearest the middle of the block from (factor u, factor v)
    ImageRgb8 small(rgb.width / factor, rgb.height / factor, 3);
    for (int v = 0; v < small.height; ++v)
      for (int u = 0; u < small.width; ++u)
        for (int c = 0; c < 3; ++c) small.at(u, v, c) = rgb.at(factor * u + factor / 2, factor * v + factor / 2, c);
    Camera scaled = camera;
    scaled.width = small.width, scaled.height = small.height;
    scaled.fx /= factor, scaled.fy /= factor;  // K's pixel centres are whole: old pixel factor u + factor / 2 is u
    scaled.cx = (camera.cx - factor / 2) / factor, scaled.cy = (camera.cy - factor / 2) / factor;
    return FuseFromGround(map, small, scaled, options);
  }
  ImageMask guessed;
  std::vector<Solid> solids;
  ImageDepth depth = DepthFromGround(rgb, camera, &guessed, &solids, options);
  ELS_RETURN_IF_ERROR(map.Fuse(rgb, depth, camera, &guessed, &solids));
  return depth;
}

}  // namespace els
