// Renderer: off-screen OpenGL rendering of a Scene with OSMesa.
//
// One Renderer owns one OSMesa context (Mesa's llvmpipe; Create() fails if
// another renderer answers) and draws the ground plane and the objects with
// shading that tells metal (sharp highlights, reflections) from rubber
// (matte), and the key light's soft shadows when the style asks for them (a
// depth map rendered from the light first). One pass yields colour, metric
// depth along the optical axis and an instance mask. Not thread-safe: use a
// Renderer from one thread.
#pragma once

#include <memory>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/image.h"
#include "vision/render_style.h"
#include "world/scene.h"

namespace els {

struct Frame {
  Camera camera;
  ImageRgb8 rgb;     // 3 channels
  ImageDepth depth;  // metres; 0 where the ray meets nothing (the sky)
  ImageMask mask;    // 0 = ground or sky, k = scene object k - 1
};

inline constexpr int kMaxRenderSide = 4096;

/// A solid drawn besides the scene's objects, such as an arm's link or a
/// table: the unit cube, sphere or cylinder (spanning [-1, 1]^3, the
/// cylinder's axis z) placed and scaled by `model` (scene units). Props are
/// in the colour and depth images and cast shadows; the mask leaves them 0.
struct Prop {
  Shape shape = Shape::kCube;
  Eigen::Affine3d model = Eigen::Affine3d::Identity();
  Eigen::Vector3f color = Eigen::Vector3f::Constant(0.5f);  // linear RGB, 0 to 1
  bool metal = false;
};

/// What is drawn around the scene's objects.
struct Stage {
  std::span<const Prop> props;
  bool ground = true;  // the ground plane at z = 0
};

class Renderer {
 public:
  virtual ~Renderer() = default;

  /// Renders `scene` seen by `camera` into `frame`, reusing its buffers.
  Status Render(const Scene& scene, const Camera& camera, Frame& frame) { return Render(scene, Stage{}, camera, frame); }
  /// The same, with `stage` around the scene.
  virtual Status Render(const Scene& scene, const Stage& stage, const Camera& camera, Frame& frame) = 0;

  /// The style of the following renders (until set again; default RenderStyle{}).
  virtual void SetStyle(const RenderStyle& style) = 0;

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual const std::string& name() const = 0;
};

/// A new OSMesa context and its GL resources.
StatusOr<std::unique_ptr<Renderer>> CreateRenderer();

}  // namespace els
