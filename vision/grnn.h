// The GRNN of the paper (after Tung et al.): each 2D view encoded by a CNN,
// unprojected by its known camera into a world-frame voxel grid, pooled over
// the views (mean and variance), refined by a 3D U-Net, and trained by
// predicting a view it was not given (the 3D features sampled along each
// target ray, composited front to back by a learned opacity, and decoded to
// RGB; the same weights give the ray's depth), and, where an example has
// them, by the scene's solids. The opacity of a voxel's features is the
// map's occupancy. libtorch (CPU) stays inside grnn.cc.
//
// Work in progress (issue 37): the model, training (alone or data-parallel
// over c10d's Gloo), held-out losses and occupancy, in the module
// libels_grnn.so that els loads on first use (grnn_loader.cc), as it does the
// media module. learned_map.h paints the feature map from its occupancy.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/image.h"

namespace els {

struct GrnnOptions {
  int image = 64;            // views are resized to image x image
  int grid_xy = 32, grid_z = 16;
  Eigen::Vector3d lo{-4, -4, 0}, hi{4, 4, 2};  // the grid's world box
  int channels = 16;         // 2D and 3D feature channels (the U-Net's second level twice that)
  int ray_samples = 24;      // along each target ray
  double learning_rate = 2e-3;
  double depth_weight = 0.1;      // the depth L1 (metres) beside the RGB L1 in the loss
  double occupancy_weight = 1.0;  // the opacity's cross-entropy against the target's free and occupied samples
  double solid_weight = 1.0;      // the opacity's cross-entropy against an example's solids, where it has them
  bool depth_input = false;  // the inputs' depth is a fourth channel (RGB-D); else colour alone
  uint64_t seed = 0;
  int threads = 1;
};

/// The centre of voxel (x, y, z) of the grid, world frame.
inline Eigen::Vector3d GrnnVoxelCentre(const GrnnOptions& o, int x, int y, int z) {
  const Eigen::Vector3d step = (o.hi - o.lo).cwiseQuotient(Eigen::Vector3d(o.grid_xy, o.grid_xy, o.grid_z));
  return o.lo + step.cwiseProduct(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5));
}

struct GrnnView {
  ImageRgb8 rgb;
  ImageDepth depth;  // metres, rgb's size, 0 = none: a target's, and inputs' with depth_input
  Camera camera;
};

/// The losses of a predicted view: the mean L1 errors of colour in [0, 1]
/// and of depth in metres (over the pixels with a depth whose ray crosses the
/// grid; depth beyond it counts as where the ray leaves it), and the
/// opacity's cross-entropy against the samples of the target's rays that its
/// depth shows free or on a surface other than the ground.
struct GrnnLoss {
  double rgb = 0, depth = 0, occupancy = 0;
  double solid = 0;  // every voxel's opacity against which lie inside objects (0 without them)
};

/// A data-parallel training group: `ranks` processes, each training on its
/// own examples, average their gradients every step (c10d's ProcessGroupGloo,
/// met through a TCPStore that rank 0 serves at host:port).
struct GrnnGroup {
  int rank = 0, ranks = 1;
  std::string host = "127.0.0.1";
  int port = 29500;
  double timeout_s = 120;  // to wait for the others, at joining and at each step
};

/// One training example: views in, one view to predict, and optionally
/// which voxels of the grid lie inside the scene's objects (1) or not (0),
/// in Occupancy's order.
struct GrnnExample {
  std::vector<GrnnView> inputs;
  GrnnView target;
  std::vector<float> solid;
};

class Grnn {
 public:
  static StatusOr<std::unique_ptr<Grnn>> Create(const GrnnOptions& options);
  virtual ~Grnn() = default;

  /// One optimiser step on `batch`; its losses before the step (in a group,
  /// the mean over every rank's batch).
  virtual StatusOr<GrnnLoss> Train(std::span<const GrnnExample> batch) = 0;
  /// The mean losses of predicting each example's target, without learning.
  virtual StatusOr<GrnnLoss> Loss(std::span<const GrnnExample> examples) = 0;
  /// The view from `camera` predicted from `inputs`, image x image.
  virtual StatusOr<ImageRgb8> Predict(std::span<const GrnnView> inputs, const Camera& camera) = 0;
  /// Each voxel's occupancy in [0, 1] after lifting `views`: grid_xy^2 *
  /// grid_z values, x fastest, then y, then z.
  virtual StatusOr<std::vector<float>> Occupancy(std::span<const GrnnView> views) = 0;

  /// Joins a training group, waiting for every rank; rank 0's weights
  /// replace the others'. After it, Train averages gradients over the group.
  virtual Status Join(const GrnnGroup& group) = 0;
  /// Whether any rank of the group wants to stop (alone: `mine`). Every rank
  /// calls it before each step, so they stop together.
  virtual StatusOr<bool> AnyStops(bool mine) = 0;

  virtual int64_t Parameters() const = 0;
  /// Every weight, in one order (tests compare models).
  virtual std::vector<float> Weights() const = 0;
  /// Optimiser steps taken, counting those of loaded weights.
  virtual int64_t steps() const = 0;
  /// How the weights were made (train grnn writes its recipe, JSON), kept
  /// by Save and Load; empty if unknown.
  virtual void set_recipe(std::string recipe) = 0;
  virtual const std::string& recipe() const = 0;
  /// Its weights and the optimiser's state, through a temporary file and a
  /// rename; and back (the same options as when saved), to go on training.
  virtual Status Save(const std::string& path) = 0;
  virtual Status Load(const std::string& path) = 0;
};

}  // namespace els
