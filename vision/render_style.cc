#include "vision/render_style.h"

#include <cmath>
#include <numbers>

namespace els {

RenderStyle RandomRenderStyle(Rng& rng) {
  RenderStyle style;
  const double azimuth = rng.Uniform(0, 2 * std::numbers::pi);
  const double elevation = rng.Uniform(30, 80) * std::numbers::pi / 180;
  style.key = Eigen::Vector3f(static_cast<float>(std::cos(elevation) * std::cos(azimuth)),
                          static_cast<float>(std::cos(elevation) * std::sin(azimuth)),
                          static_cast<float>(std::sin(elevation)));
  const double fill_azimuth = azimuth + rng.Uniform(0.5, 1.5) * std::numbers::pi;
  style.fill = Eigen::Vector3f(static_cast<float>(std::cos(fill_azimuth)), static_cast<float>(std::sin(fill_azimuth)),
                           static_cast<float>(rng.Uniform(0.3, 1.0)));
  for (int i = 0; i < 3; ++i) style.gains[i] = static_cast<float>(rng.Uniform(0.6, 1.4));
  style.ground = static_cast<float>(rng.Uniform(0.15, 0.4));
  style.exposure = static_cast<float>(std::exp(rng.Uniform(std::log(0.35), std::log(1.4))));  // -1.5 to +0.5 stops
  style.saturation = static_cast<float>(rng.Uniform(0.5, 1.0));
  style.gamma = static_cast<float>(std::exp(rng.Uniform(std::log(0.8), std::log(1.25))));
  for (int i = 0; i < 3; ++i) style.white[i] = static_cast<float>(rng.Uniform(0.92, 1.08));
  style.cube_bevel = static_cast<float>(rng.Uniform(0, kMaxCubeBevel));
  style.shadow = static_cast<float>(rng.Uniform(0.2, 0.9));
  style.shadow_blur = static_cast<float>(rng.Uniform(0.05, 0.3));
  const double gradient_azimuth = rng.Uniform(0, 2 * std::numbers::pi), gradient = rng.Uniform(0, 0.08);
  style.light_gradient = Eigen::Vector2f(static_cast<float>(gradient * std::cos(gradient_azimuth)),
                                         static_cast<float>(gradient * std::sin(gradient_azimuth)));
  return style;
}

}  // namespace els
