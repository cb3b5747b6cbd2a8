// CLEVR's object attributes: shape, colour, size and material.
//
// Names are CLEVR's, in lower case. Sizes are CLEVR's nominal radii, read as
// metres. All functions are pure and thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace els {

enum class Shape { kCube, kSphere, kCylinder, kBowl };
enum class Color { kGray, kRed, kBlue, kGreen, kBrown, kPurple, kCyan, kYellow };
enum class SizeClass { kSmall, kLarge };
enum class Material { kRubber, kMetal };

std::string_view Name(Shape shape);
std::string_view Name(Color color);
std::string_view Name(SizeClass size);
std::string_view Name(Material material);

/// All names of each attribute, in enum order (for messages and completion).
std::span<const std::string> ShapeNames();
std::span<const std::string> ColorNames();
std::span<const std::string> SizeNames();
std::span<const std::string> MaterialNames();

/// The names of the attribute called `attribute` ("color", "size", "shape",
/// "material"); empty for another word.
std::span<const std::string> ValueNames(std::string_view attribute);

std::optional<Shape> ParseShape(std::string_view name);
std::optional<Color> ParseColor(std::string_view name);
std::optional<SizeClass> ParseSize(std::string_view name);
std::optional<Material> ParseMaterial(std::string_view name);

/// CLEVR's sRGB value of a colour, each channel in [0, 255].
Eigen::Vector3i Rgb(Color color);

/// CLEVR's nominal radius: 0.7 m large, 0.35 m small. Objects of one size keep
/// at least this far (plus a gap) from each other when a scene is generated.
double Radius(SizeClass size);

/// Half-extents (x, y, z) of the object's box before yaw, in metres: a cube
/// has half-side r, a sphere and a cylinder radius r and half-height r (as in
/// CLEVR's renders: its depth maps put cube faces r from the centre), a bowl
/// radius r and half-height r/2.
Eigen::Vector3d HalfExtents(Shape shape, SizeClass size);

/// A bowl's wall and floor thickness as a fraction of its radius (its
/// physical shape, world/physics.h: a floor disc and a ring of walls).
inline constexpr double kBowlWall = 0.1;

}  // namespace els
