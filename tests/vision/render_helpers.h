// Scenes rendered off-screen for the vision tests: one renderer per test
// binary, views framed as a whole scene would be, and how well proposals
// cover an object.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "vision/feature_map.h"
#include "vision/ground_lifting.h"
#include "vision/proposals.h"
#include "vision/renderer.h"
#include "vision/snapshot.h"
#include "world/generator.h"
#include "world/intersection.h"

namespace els {

inline Renderer& TheRenderer() {
  static std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  return *renderer;
}

inline Frame RenderView(const Scene& scene, double azimuth, double elevation, int width = 320, int height = 240) {
  const Framing framing = FrameScene(scene, static_cast<double>(width) / height);
  Frame frame;
  EXPECT_TRUE(TheRenderer()
                  .Render(scene, CameraForView({azimuth, elevation}, framing.target, framing.distance_m, width, height),
                          frame)
                  .ok());
  return frame;
}

inline size_t VoxelAt(const FeatureMap& map, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (p - map.grid().min_corner) / map.grid().voxel_m;
  return map.Index(static_cast<int>(q.x()), static_cast<int>(q.y()), static_cast<int>(q.z()));
}

// The best 3D IoU of a proposal with `object`.
inline double BestIou(const std::vector<Proposal>& proposals, const Object& object) {
  double best = 0;
  for (const Proposal& p : proposals) best = std::max(best, Iou3d(p.box, object.box));
  return best;
}

// A generated scene of `objects` objects.
inline Scene Generated(int objects, uint64_t seed) {
  GeneratorOptions options;
  options.num_objects = objects;
  return GenerateScene(options, seed).value();
}

// Two small spheres 3 m out on either side, which frame a view of a few
// objects as a whole scene's would (so they are some 100 pixels wide).
inline void AddFramingSpheres(Scene& scene) {
  for (double at : {-3.0, 3.0}) scene.Add(MakeObject(Shape::kSphere, Color::kGreen, SizeClass::kSmall, Material::kRubber, at, at, 0));
}

}  // namespace els
