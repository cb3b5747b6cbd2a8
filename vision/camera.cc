#include "vision/camera.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

namespace els {

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

Eigen::Vector3d Camera::Project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy, p_C.z()};
}

Status CheckView(const View& view) {
  if (!(view.elevation_deg >= 0 && view.elevation_deg < 90))
  {
    char text[80];
    std::snprintf(text, sizeof text, "elevation must be in [0, 90) degrees, got %g", view.elevation_deg);
    return InvalidArgument(text);
  }
  if (!std::isfinite(view.azimuth_deg)) return InvalidArgument("azimuth must be a finite number");
  return Status::Ok();
}

Camera CameraForView(const View& view, const Eigen::Vector3d& target, double distance_m, int width,
                     int height) {
  const double az = view.azimuth_deg * std::numbers::pi / 180;
  const double el = view.elevation_deg * std::numbers::pi / 180;
  // Direction the camera looks along (world frame).
  const Eigen::Vector3d forward(-std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), -std::sin(el));
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 1.09375 * width;
  camera.cx = width / 2.0;
  camera.cy = height / 2.0;
  Eigen::Matrix3d R_WC;
  R_WC << right, down, forward;
  camera.X_WC.linear() = R_WC;
  camera.X_WC.translation() = target - distance_m * forward;
  return camera;
}

std::string CameraToJson(const Camera& camera, double depth_scale) {
  nlohmann::json j;
  j["width"] = camera.width;
  j["height"] = camera.height;
  const Eigen::Matrix3d k = camera.K();
  j["K"] = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) j["K"].push_back({k(r, 0), k(r, 1), k(r, 2)});
  const Eigen::Matrix4d x = camera.X_WC.matrix();
  j["world_from_camera"] = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) j["world_from_camera"].push_back({x(r, 0), x(r, 1), x(r, 2), x(r, 3)});
  j["depth_scale"] = depth_scale;
  return j.dump(1) + "\n";
}

}  // namespace els
