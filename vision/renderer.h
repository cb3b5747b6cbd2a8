// Renderer: off-screen OpenGL rendering of a Scene with OSMesa.
//
// One Renderer owns one OSMesa context (Mesa's llvmpipe; Create() fails if
// another renderer answers) and draws the ground plane and the objects with
// shading that tells metal (sharp highlights, reflections) from rubber
// (matte). One pass yields colour, metric depth along the optical axis and
// an instance mask. Not thread-safe: use a Renderer from one thread.
#pragma once

#include <memory>
#include <string>

#include "lang/status.h"
#include "vision/camera.h"
#include "vision/image.h"
#include "world/scene.h"

namespace els {

struct Frame {
  Camera camera;
  ImageRgb8 rgb;     // 3 channels
  ImageDepth depth;  // metres; 0 where the ray meets nothing (the sky)
  ImageMask mask;    // 0 = ground or sky, k = scene object k - 1
};

inline constexpr int kMaxRenderSide = 4096;

class Renderer {
 public:
  static StatusOr<std::unique_ptr<Renderer>> Create();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` seen by `camera` into `frame`, reusing its buffers.
  Status Render(const Scene& scene, const Camera& camera, Frame& frame);

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& name() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace els
