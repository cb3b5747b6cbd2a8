#include "world/attributes.h"

#include <array>
#include <cmath>

namespace els {
namespace {

const std::array<std::string, 4> kShapes = {"cube", "sphere", "cylinder", "bowl"};
const std::array<std::string, 8> kColors = {"gray", "red",    "blue", "green",
                                            "brown", "purple", "cyan", "yellow"};
const std::array<std::string, 2> kSizes = {"small", "large"};
const std::array<std::string, 2> kMaterials = {"rubber", "metal"};

template <typename Enum, size_t N>
std::optional<Enum> Find(const std::array<std::string, N>& names, std::string_view name) {
  for (size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

}  // namespace

std::string_view Name(Shape v) { return kShapes[static_cast<size_t>(v)]; }
std::string_view Name(Color v) { return kColors[static_cast<size_t>(v)]; }
std::string_view Name(SizeClass v) { return kSizes[static_cast<size_t>(v)]; }
std::string_view Name(Material v) { return kMaterials[static_cast<size_t>(v)]; }

std::span<const std::string> ShapeNames() { return kShapes; }
std::span<const std::string> ColorNames() { return kColors; }
std::span<const std::string> SizeNames() { return kSizes; }
std::span<const std::string> MaterialNames() { return kMaterials; }

std::span<const std::string> ValueNames(std::string_view attribute) {
  if (attribute == "color") return kColors;
  if (attribute == "shape") return kShapes;
  if (attribute == "size") return kSizes;
  if (attribute == "material") return kMaterials;
  return {};
}

std::optional<Shape> ParseShape(std::string_view n) { return Find<Shape>(kShapes, n); }
std::optional<Color> ParseColor(std::string_view n) { return Find<Color>(kColors, n); }
std::optional<SizeClass> ParseSize(std::string_view n) { return Find<SizeClass>(kSizes, n); }
std::optional<Material> ParseMaterial(std::string_view n) { return Find<Material>(kMaterials, n); }

Eigen::Vector3i Rgb(Color color) {
  static const std::array<Eigen::Vector3i, 8> kRgb = {
      Eigen::Vector3i(87, 87, 87),   Eigen::Vector3i(173, 35, 35),  Eigen::Vector3i(42, 75, 215),
      Eigen::Vector3i(29, 105, 20),  Eigen::Vector3i(129, 74, 25),  Eigen::Vector3i(129, 38, 192),
      Eigen::Vector3i(41, 208, 208), Eigen::Vector3i(255, 238, 51)};
  return kRgb[static_cast<size_t>(color)];
}

double Radius(SizeClass size) { return size == SizeClass::kLarge ? 0.7 : 0.35; }

Eigen::Vector3d HalfExtents(Shape shape, SizeClass size) {
  const double r = Radius(size);
  switch (shape) {
    case Shape::kCube:
    case Shape::kSphere:
    case Shape::kCylinder:
      return {r, r, r};
    case Shape::kBowl:
      return {r, r, r / 2};
  }
  return {r, r, r};
}

}  // namespace els
