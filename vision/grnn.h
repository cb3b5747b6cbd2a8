// The GRNN of the paper (after Tung et al.): each 2D view encoded by a CNN,
// unprojected by its known camera into a world-frame voxel grid, averaged
// over the views, refined by a 3D U-Net, and trained by predicting a view it
// was not given (the 3D features projected into the target camera, composited
// along each ray and decoded to RGB). libtorch (CPU) stays inside grnn.cc.
//
// Work in progress (issue 37): the model, training and a held-out loss, in
// the module libels_grnn.so that els loads on first use (grnn_loader.cc), as
// it does the media module; the map from its features is not built yet.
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
  uint64_t seed = 0;
  int threads = 1;
};

struct GrnnView {
  ImageRgb8 rgb;
  Camera camera;
};

/// One training example: views in, one view to predict.
struct GrnnExample {
  std::vector<GrnnView> inputs;
  GrnnView target;
};

class Grnn {
 public:
  static StatusOr<std::unique_ptr<Grnn>> Create(const GrnnOptions& options);
  virtual ~Grnn() = default;

  /// One optimiser step on `batch`; its mean L1 loss before the step.
  virtual StatusOr<double> Train(std::span<const GrnnExample> batch) = 0;
  /// The mean L1 loss of predicting each example's target, without learning.
  virtual StatusOr<double> Loss(std::span<const GrnnExample> examples) = 0;
  /// The target view predicted from the inputs, image x image.
  virtual StatusOr<ImageRgb8> Predict(const GrnnExample& example) = 0;
  virtual int64_t Parameters() const = 0;
  /// Its weights, through a temporary file and a rename; and back (the
  /// same options as when saved).
  virtual Status Save(const std::string& path) = 0;
  virtual Status Load(const std::string& path) = 0;
};

}  // namespace els
