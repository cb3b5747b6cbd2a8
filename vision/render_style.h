// RenderStyle: how the renderer lights a frame, grades its colours and
// rounds cubes' edges.
//
// The default is els's fixed studio light and sharp cubes. RandomRenderStyle
// draws the variations a dataset can be rendered under (`dataset generate
// --style random`), so that detectors trained on it do not learn one
// renderer's look: light directions and strengths, soft shadows, light that
// falls off across the ground, the ground's gray, a camera-like grade
// (exposure, saturation, gamma, white balance), and bevelled cubes like
// CLEVR's own (its "SmoothCube").
#pragma once

#include <Eigen/Core>

#include "world/random.h"

namespace els {

inline constexpr float kMaxCubeBevel = 0.25f;

struct RenderStyle {
  Eigen::Vector3f key{-0.4f, -0.5f, 0.8f};  // towards the key light, world frame (any length)
  Eigen::Vector3f fill{0.6f, -0.2f, 0.4f};  // towards the fill light
  Eigen::Vector3f gains{1, 1, 1};           // ambient, key and fill, relative to the default
  float ground = 0.25f;                     // the ground's gray albedo (linear)
  // The grade, applied after shading: 1 leaves colours as shaded.
  float exposure = 1, saturation = 1, gamma = 1;
  Eigen::Vector3f white{1, 1, 1};  // per-channel gain (white balance)
  float cube_bevel = 0;  // radius of cubes' rounded edges over their half side, 0 to kMaxCubeBevel
  float shadow = 0;         // the share of the key light an object takes from what is behind it (0: no shadows)
  float shadow_blur = 0.1f;  // the half width of a shadow's soft edge, metres
  Eigen::Vector2f light_gradient{0, 0};  // the lights scale by 1 + dot(xy, this) (xy in metres), 0.5 to 1.5

  bool Graded() const {
    return exposure != 1 || saturation != 1 || gamma != 1 || white != Eigen::Vector3f::Ones();
  }
};

/// A style drawn around the default: the key light anywhere above 30
/// degrees elevation, gains 0.6 to 1.4, ground 0.15 to 0.4, exposure 0.35 to
/// 1.4 (log-uniform), saturation 0.5 to 1, gamma 0.8 to 1.25, white balance
/// within 8%, cube bevel 0 to kMaxCubeBevel, shadows of 0.2 to 0.9 of the key
/// light with soft edges 0.05 to 0.3 wide, the lights growing by up to 8% a
/// metre in some direction.
RenderStyle RandomRenderStyle(Rng& rng);

}  // namespace els
