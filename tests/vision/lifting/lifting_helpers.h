// Scenes and measures the colour lifting's tests share.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "vision/feature_map.h"
#include "vision/ground_lifting.h"
#include "vision/proposals.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "world/generator.h"
#include "world/intersection.h"
#include "tests/vision/render_helpers.h"
#include "vision/lifting/lifter.h"

namespace els {

// Twelve generated scenes of six objects (72 in all), each seen from its own
// azimuth at `elevation`, width x height, and lifted from colour: how many of
// the objects a proposal covers at IoU 0.5; `lifted` gets each view's lifted
// depth size.
inline int FoundInLiftedViews(double elevation, int width = 320, int height = 240,
                       std::vector<std::array<int, 2>>* lifted = nullptr) {
  int found = 0;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    const Scene scene = Generated(6, 300 + seed);
    const Frame frame = RenderView(scene, 30.0 * seed, elevation, width, height);
    FeatureMap map;
    const StatusOr<ImageDepth> depth = FuseFromGround(map, frame.rgb, frame.camera);
    EXPECT_TRUE(depth.ok());
    if (!depth.ok()) continue;
    if (lifted != nullptr) lifted->push_back({depth->width, depth->height});
    const std::vector<Proposal> proposals = ProposeBoxes(map);
    for (const Object& o : scene.objects()) found += BestIou(proposals, o) >= 0.5;
  }
  return found;
}

// A large blue cylinder and `behind` at (x, y), both seen from azimuth 0 and
// `elevation` and lifted from colour alone: the best 3D IoU of a proposal
// with each of the two. `framed`: with AddFramingSpheres (so the two are not
// the whole image).
inline std::array<double, 2> LiftBehindACylinder(const Object& behind, double elevation = 30, bool framed = false) {
  Scene scene;
  scene.Add(MakeObject(Shape::kCylinder, Color::kBlue, SizeClass::kLarge, Material::kRubber, 0, -0.5, 0));
  scene.Add(behind);
  if (framed) AddFramingSpheres(scene);
  const Frame frame = RenderView(scene, 0, elevation);
  FeatureMap map;
  EXPECT_TRUE(FuseFromGround(map, frame.rgb, frame.camera).ok());
  const std::vector<Proposal> proposals = ProposeBoxes(map);
  return {BestIou(proposals, scene.object(0)), BestIou(proposals, scene.object(1))};
}

// Of the pixels the render shows as an object's (`object`) or as ground its
// rays meet (otherwise): how many the lifting called an object's, and of how many.
inline std::pair<int, int> CalledObject(const Frame& frame, const ImageMask& guessed, bool object) {
  int called = 0, all = 0;
  for (size_t i = 0; i < guessed.pixels.size(); ++i) {
    if (object ? frame.mask.pixels[i] == 0 : frame.mask.pixels[i] != 0 || frame.depth.pixels[i] <= 0) continue;
    ++all;
    called += guessed.pixels[i] != 0;
  }
  return {called, all};
}

// `object` with two small rubber spheres far off, so that a view of the
// scene frames it as small as CLEVR's views show their objects.
inline Scene AsSmallAsInClevr(const Object& object, Color spheres = Color::kBlue) {
  Scene scene;
  scene.Add(object);
  for (double x : {-3.0, 3.0}) scene.Add(MakeObject(Shape::kSphere, spheres, SizeClass::kSmall, Material::kRubber, x, x, 0));
  return scene;
}

// `frame` rendered at twice its size, then each 2 x 2 block's colour
// averaged: the soft edges of an anti-aliased render (Blender's, CLEVR's).
// The mask keeps a block's object only where all four pixels agree (else
// kMixed).
inline constexpr uint8_t kMixed = 255;
inline Frame Halved(const Frame& big) {
  Frame frame;
  frame.camera = big.camera;
  frame.camera.width /= 2, frame.camera.height /= 2;
  frame.camera.fx /= 2, frame.camera.fy /= 2, frame.camera.cx /= 2, frame.camera.cy /= 2;
  const int w = frame.camera.width, h = frame.camera.height;
  frame.rgb = ImageRgb8(w, h, 3);
  frame.depth = ImageDepth(w, h, 1, 0.0f);
  frame.mask = ImageMask(w, h, 1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c) {
        int sum = 2;
        for (int i = 0; i < 4; ++i) sum += big.rgb.at(2 * u + i % 2, 2 * v + i / 2, c);
        frame.rgb.at(u, v, c) = static_cast<uint8_t>(sum / 4);
      }
      const uint8_t m = big.mask.at(2 * u, 2 * v);
      bool same = true;
      for (int i = 1; i < 4; ++i) same = same && big.mask.at(2 * u + i % 2, 2 * v + i / 2) == m;
      frame.mask.at(u, v) = same ? m : kMixed;
      frame.depth.at(u, v) = big.depth.at(2 * u, 2 * v);
    }
  return frame;
}

// Of the pixels the render shows as scene object `object`'s, the share that
// the lifter's largest region among them holds, and that region.
inline std::pair<double, int> HeldBy(const Frame& frame, const Lifter& lifter, int object) {
  std::map<int, int> count;
  int all = 0;
  for (size_t i = 0; i < frame.mask.pixels.size(); ++i) {
    if (frame.mask.pixels[i] != object + 1) continue;
    ++all;
    if (lifter.labels()[i] >= 0) ++count[lifter.labels()[i]];
  }
  std::pair<double, int> best{0, -1};
  for (const auto& [k, n] : count)
    if (n > best.first * all) best = {static_cast<double>(n) / all, k};
  return best;
}

/// The lifting's stages in order, for running a lifter up to one of them.
enum class Through { kGround, kRegions, kFit, kCamouflage, kCuts, kJoins };

/// Runs `lifter`'s stages from the first through `last`.
inline void RunThrough(Lifter& lifter, Through last) {
  lifter.FindGround();
  if (last >= Through::kRegions) lifter.MakeRegions();
  if (last >= Through::kFit) lifter.FitRegions();
  if (last >= Through::kCamouflage) lifter.FindCamouflaged();
  if (last >= Through::kCuts) lifter.CutTouching();
  if (last >= Through::kJoins) lifter.JoinParts();
}

/// The lifter's regions of `min_pixels` or more.
inline int RegionsOf(const Lifter& lifter, int min_pixels) {
  int n = 0;
  for (const Region& r : lifter.regions()) n += r.pixels >= min_pixels;
  return n;
}

}  // namespace els
