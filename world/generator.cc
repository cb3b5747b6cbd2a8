#include "world/generator.h"

#include <cmath>
#include <numbers>
#include <string>

#include "world/intersection.h"
#include "world/random.h"

namespace els {
namespace {

// The reference directions on the ground: left, right, front, behind.
constexpr double kDirections[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};

bool Acceptable(const Scene& scene, const Object& candidate, const GeneratorOptions& options) {
  const double r = Radius(candidate.size);
  for (const Object& other : scene.objects()) {
    const double dx = candidate.box.center.x() - other.box.center.x();
    const double dy = candidate.box.center.y() - other.box.center.y();
    if (std::hypot(dx, dy) - r - Radius(other.size) < options.min_gap_m) return false;
    for (const auto& dir : kDirections) {
      const double margin = dx * dir[0] + dy * dir[1];
      if (margin > 0 && margin < options.margin_m) return false;
    }
    if (Interpenetrate(candidate.box, other.box)) return false;
  }
  return true;
}

Object RandomObject(Rng& rng, double bowl_fraction) {
  Shape shape = static_cast<Shape>(rng.Index(3));  // no bowls in CLEVR scenes
  if (bowl_fraction > 0 && rng.Uniform() < bowl_fraction) shape = Shape::kBowl;
  const Color color = static_cast<Color>(rng.Index(8));
  const SizeClass size = static_cast<SizeClass>(rng.Index(2));
  const Material material = static_cast<Material>(rng.Index(2));
  const double yaw = rng.Uniform(0, 2 * std::numbers::pi);
  return MakeObject(shape, color, size, material, 0, 0, yaw);
}

}  // namespace

StatusOr<Scene> GenerateScene(const GeneratorOptions& options, uint64_t seed) {
  if (options.num_objects < 1 || options.num_objects > kMaxObjects) {
    return InvalidArgument("number of objects must be from 1 to " + std::to_string(kMaxObjects) +
                           ", got " + std::to_string(options.num_objects));
  }
  Rng rng(seed);
  for (int restart = 0; restart < options.max_restarts; ++restart) {
    Scene scene;
    bool placed_all = true;
    while (placed_all && static_cast<int>(scene.size()) < options.num_objects) {
      if (options.interrupted && options.interrupted()) return Interrupted();
      placed_all = false;
      Object candidate = RandomObject(rng, options.bowl_fraction);
      for (int attempt = 0; attempt < options.max_tries; ++attempt) {
        candidate.box.center.x() = rng.Uniform(-options.half_width_m, options.half_width_m);
        candidate.box.center.y() = rng.Uniform(-options.half_width_m, options.half_width_m);
        if (Acceptable(scene, candidate, options)) {
          scene.Add(std::move(candidate));
          placed_all = true;
          break;
        }
      }
    }
    if (placed_all) return scene;
  }
  return FailedPrecondition("could not place " + std::to_string(options.num_objects) +
                            " objects in " + std::to_string(options.max_restarts) +
                            " attempts; ask for fewer objects");
}

}  // namespace els
