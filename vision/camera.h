// Camera: pinhole intrinsics and a pose in the world.
//
// Axes are OpenCV's: x right, y down, z forward (the optical axis). X_WC maps
// camera coordinates to world coordinates. K is OpenCV's too: pixel (u, v)'s
// centre is at (u, v), as the renderer draws it. A view (azimuth, elevation)
// puts the camera on a sphere around a target: azimuth 0 is the reference
// viewer, south of the target looking along +y; azimuth grows
// counter-clockwise seen from above (90 looks along -x); elevation is the
// angle above the ground.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "lang/base/status.h"

namespace els {

struct Camera {
  int width = 0, height = 0;    // pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  Eigen::Matrix3d K() const;
  /// The pixel (u, v) and depth along the optical axis of a world point.
  Eigen::Vector3d Project(const Eigen::Vector3d& p_W) const;
};

struct View {
  double azimuth_deg = 0;
  double elevation_deg = 30;
};

/// Validates a view: elevation in [0, 90), any azimuth.
Status CheckView(const View& view);

/// A camera of `width` x `height` pixels with CLEVR's field of view (focal
/// length 1.09375 * width), `distance_m` from `target` along `view`.
Camera CameraForView(const View& view, const Eigen::Vector3d& target, double distance_m, int width,
                     int height);

/// The camera file written beside each render (and read by `load`):
/// {"width", "height", "K": 3x3, "world_from_camera": 4x4, "depth_scale"}.
std::string CameraToJson(const Camera& camera, double depth_scale);

struct CameraFile {
  Camera camera;
  double depth_scale = 1000;
};

/// Reads a camera file. K must be a pinhole matrix with positive focal
/// lengths, world_from_camera a rigid transform (rotation orthonormal to
/// 1e-4, last row 0 0 0 1); errors name the file and the field.
StatusOr<CameraFile> CameraFromJson(std::string_view text, const std::string& source);

/// A camera whose K puts pixel (u, v)'s centre at (u + 0.5, v + 0.5), as
/// Blender's does (CLEVR's files: their pixel_coords are K's projections
/// rounded), made OpenCV's.
Camera FromBlenderPixels(Camera camera);

}  // namespace els
