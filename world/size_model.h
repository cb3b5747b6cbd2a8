// The learned size part of the paper's "what" module: a noun phrase -> a
// distribution of box sizes.
//
// Per shape and size class it keeps how often that kind was seen in training
// and a diagonal Gaussian over its half-extents. Sample() draws the shape and
// size class a noun phrase leaves open in proportion to those counts, then
// the half-extents. A kind never seen in training (bowls: CLEVR has none)
// gets its nominal size (world/attributes.h). The same model serves the 3D
// canvas (box half-extents in metres) and the 2D baseline (half width and
// height of the box in the reference image, z = 0). Deterministic for a
// seed; thread-safe for reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lang/base/status.h"
#include "world/attributes.h"
#include "world/random.h"
#include "world/scene.h"

namespace els {

struct SizeExample {
  Shape shape = Shape::kCube;
  SizeClass size = SizeClass::kSmall;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

struct SizeDraw {
  Shape shape = Shape::kCube;
  SizeClass size = SizeClass::kSmall;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

class SizeModel {
 public:
  static StatusOr<SizeModel> Train(std::span<const SizeExample> examples);

  /// A shape, size class and half-extents for a noun phrase that states
  /// `shape` and `size` or leaves them open.
  SizeDraw Sample(std::optional<Shape> shape, std::optional<SizeClass> size, Rng& rng) const;

  /// How many training examples of this kind there were.
  int Count(Shape shape, SizeClass size) const { return kinds_[Index(shape, size)].count; }
  Eigen::Vector3d Mean(Shape shape, SizeClass size) const;

  std::string ToJson() const;
  static StatusOr<SizeModel> FromJson(std::string_view text, const std::string& source);

 private:
  struct Kind {
    int count = 0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sigma = Eigen::Vector3d::Zero();
  };
  static int Index(Shape shape, SizeClass size) { return 2 * static_cast<int>(shape) + static_cast<int>(size); }
  std::array<Kind, 8> kinds_;
};

/// One example per object of `scene`.
std::vector<SizeExample> SizeExamples(const Scene& scene);

}  // namespace els
