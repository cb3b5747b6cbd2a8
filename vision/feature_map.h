// FeatureMap: a voxel grid over the workspace in the world frame, filled
// from RGB-D views (the paper's lifting of images into a 3D feature map;
// here with hand-made channels, not a learned network).
//
// The grid is fixed in the world, so it does not move when the camera does.
// Fusion is projective: every voxel centre is projected into the view and
// compared with the depth measured at that pixel:
//   - surface: the centre lies within `margin` of the measured depth
//     (counts views), or, behind a guessed depth, within `guessed_reach`
//     (a lifted surface is often a few centimetres too near; a face seen
//     at a grazing angle, like a top, would fall between voxel centres);
//   - free: it lies more than `margin` in front of it (counts views that
//     saw through it);
//   - colour: the mean sRGB colour of its surface observations;
//   - inside: within a shape the view was lifted into, where the view did
//     not see it ("load rgb" fits whole shapes: this completes each, its
//     back and what a nearer object hides; counts views);
// anything else (behind a surface, outside the image, no depth) is unknown
// for that view. A voxel is occupied when more views saw a surface in it
// than saw through it (the inside channel is only read by the what
// detector's crops of maps of lifted views alone). Fusing several views of
// one scene adds evidence.
// Not thread-safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/image.h"
#include "world/attributes.h"
#include "world/box.h"

namespace els {

/// A shape a colour image was lifted into: a cube filling `box`, or the
/// sphere or upright cylinder inscribed in it, or a bowl (a hemisphere's wall,
/// rim up, kBowlWall of its radius thick); `score` in (0, 1] says how far to
/// trust it (a bad fit or a small region scores less).
struct Solid {
  Shape shape = Shape::kCube;
  Box box;
  double score = 1;

  bool Holds(const Eigen::Vector3d& p) const;
};

struct MapGrid {
  Eigen::Vector3d min_corner{-4, -4, 0};  // metres, world frame
  double voxel_m = 0.05;
  int nx = 160, ny = 160, nz = 40;        // 8 x 8 x 2 m
  double margin_m = 0.05;                 // surface band half-width
  double guessed_reach_m = 0.15;          // how far behind a guessed depth its band reaches
};

class FeatureMap {
 public:
  explicit FeatureMap(const MapGrid& grid = MapGrid());

  /// Fuses one view. The images must be camera.width x camera.height;
  /// depths must be finite and non-negative (0 = none). Pixels non-zero in
  /// `guessed` (if given, of the same size) have a depth that was guessed,
  /// not measured: what they say of a voxel weighs a quarter of a
  /// measurement, so a guess does not overrule a view that measured.
  /// Voxels of one of `solids` (if given: the shapes its guesses came from)
  /// that the view did not see (behind its surfaces, outside the image, or
  /// where it has no depth) count as that shape's hidden inside (`inside`),
  /// and the map keeps the solids whose centres lie over its grid (`solids`;
  /// one off it was fitted to something outside the workspace).
  Status Fuse(const ImageRgb8& rgb, const ImageDepth& depth, const Camera& camera, const ImageMask* guessed = nullptr,
              const std::vector<Solid>* solids = nullptr);

  /// Forgets every view.
  void Clear();
  /// Forgets what the views said of the voxels whose centres lie in `box`
  /// (a robot cuts its own gripper and what it holds out of its view), and
  /// the solids whose centres lie in it.
  void Forget(const Box& box);
  /// Calls f(i) for each voxel i whose centre lies in `box`.
  void ForEachVoxelIn(const Box& box, const std::function<void(size_t)>& f) const;
  /// Sets voxel i's evidence outright: weighted surface, free and inside
  /// counts and its colour (an imagined canvas is painted, not fused).
  void Paint(size_t i, int surface, int free, const Eigen::Vector3f& colour, int inside = 0);
  /// Counts the views a painted map came from (the learned lifting paints
  /// it from its views), `measured` of them with depth.
  void PaintedFrom(int views, int measured) {
    views_ = views;
    measured_views_ = measured;
    shaped_views_ = 0;
    learned_ = true;
  }

  const MapGrid& grid() const { return grid_; }
  int views() const { return views_; }
  /// Views fused with no guessed pixels (RGB-D, not "load rgb").
  int measured_views() const { return measured_views_; }
  /// Whether every view fused was lifted from colour alone ("load rgb").
  bool lifted_only() const { return views_ > 0 && measured_views_ == 0; }
  /// Whether the learned lifting painted the map (PaintedFrom) and no view
  /// was fused since.
  bool learned() const { return learned_; }
  /// Whether every view fused came with the shapes it was lifted into.
  bool shaped_only() const { return views_ > 0 && shaped_views_ == views_; }
  /// The shapes of every view fused with solids, in the order fused.
  const std::vector<Solid>& solids() const { return solids_; }
  size_t size() const { return surface_.size(); }
  size_t Index(int x, int y, int z) const { return (static_cast<size_t>(z) * grid_.ny + y) * grid_.nx + x; }
  Eigen::Vector3d Center(int x, int y, int z) const;

  /// Views that saw a surface at, or through, voxel i, weighted: a
  /// measured depth counts kMeasured, a guessed one 1.
  static constexpr int kMeasured = 4;
  int surface(size_t i) const { return surface_[i]; }
  int free(size_t i) const { return free_[i]; }
  bool occupied(size_t i) const { return surface_[i] > free_[i]; }
  /// Views whose guessed shape held voxel i hidden inside it, weighted as
  /// guesses; it stays unknown for occupancy (proposals do not read it).
  int inside(size_t i) const { return inside_[i]; }
  /// Mean sRGB colour in [0, 1] of the voxel's surface observations.
  Eigen::Vector3f color(size_t i) const;

  struct Counts {
    size_t occupied = 0, free = 0, unknown = 0;
  };
  Counts Count() const;

  /// The occupied voxels as coloured points (ASCII PLY), for MeshLab or Open3D.
  std::string ToPly() const;

 private:
  MapGrid grid_;
  int views_ = 0, measured_views_ = 0, shaped_views_ = 0;
  bool learned_ = false;
  std::vector<uint16_t> surface_, free_, inside_;
  std::vector<float> rgb_sum_;  // 3 per voxel
  std::vector<Solid> solids_;
};

/// The occupied voxels drawn from `camera` as shaded squares with a depth
/// test, on a grey background: a picture of what the map holds.
ImageRgb8 RenderMap(const FeatureMap& map, const Camera& camera);

}  // namespace els
