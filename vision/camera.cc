#include "vision/camera.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <utility>

#include "lang/base/json_reader.h"
#include "lang/base/json_text.h"
#include "world/scene.h"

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
  if (!(std::abs(view.azimuth_deg) <= 360)) {
    char text[80];
    std::snprintf(text, sizeof text, "azimuth must be in [-360, 360] degrees, got %g", view.azimuth_deg);
    return InvalidArgument(text);
  }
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
  return DumpJson(j, 1) + "\n";
}

Camera FromBlenderPixels(Camera camera) {
  camera.cx -= 0.5, camera.cy -= 0.5;
  return camera;
}

StatusOr<CameraFile> CameraFromJson(std::string_view text, const std::string& source) {
  using json_reader::Node;
  ELS_ASSIGN_OR_RETURN(doc, json_reader::Parse(text, source));
  const Node root(doc, source, "");
  CameraFile file;
  Camera& c = file.camera;
  for (auto [name, value] : {std::pair<const char*, int*>{"width", &c.width}, {"height", &c.height}}) {
    ELS_ASSIGN_OR_RETURN(node, root.Field(name));
    ELS_ASSIGN_OR_RETURN(v, node.Number());
    if (!(v >= 1 && v <= 16384 && v == std::floor(v))) return node.Error("expected a whole number of pixels, 1 to 16384");
    *value = static_cast<int>(v);
  }
  ELS_ASSIGN_OR_RETURN(k, root.Field("K"));
  ELS_ASSIGN_OR_RETURN(k_rows, k.ArraySize());
  if (k_rows != 3) return k.Error("expected a 3x3 matrix");
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r) {
    ELS_ASSIGN_OR_RETURN(row, k.At(static_cast<size_t>(r)).Numbers(3));
    for (int i = 0; i < 3; ++i) K(r, i) = row[i];
  }
  if (!(K(0, 0) > 0 && K(1, 1) > 0) || K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1)
    return k.Error("expected a pinhole matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0");
  c.fx = K(0, 0);
  c.fy = K(1, 1);
  c.cx = K(0, 2);
  c.cy = K(1, 2);
  ELS_ASSIGN_OR_RETURN(x, root.Field("world_from_camera"));
  ELS_ASSIGN_OR_RETURN(x_rows, x.ArraySize());
  if (x_rows != 4) return x.Error("expected a 4x4 matrix");
  Eigen::Matrix4d X;
  for (int r = 0; r < 4; ++r) {
    ELS_ASSIGN_OR_RETURN(row, x.At(static_cast<size_t>(r)).Numbers(4));
    for (int i = 0; i < 4; ++i) X(r, i) = row[i];
  }
  const Eigen::Matrix3d R = X.topLeftCorner<3, 3>();
  if (!X.allFinite() || X.row(3) != Eigen::RowVector4d(0, 0, 0, 1) ||
      !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-4) || R.determinant() < 0)
    return x.Error("expected a rigid transform: an orthonormal rotation, a translation, and 0 0 0 1 below");
  const double far = X.topRightCorner<3, 1>().cwiseAbs().maxCoeff();
  if (far > kWorldExtentM) {
    char text[96];
    std::snprintf(text, sizeof text, "the camera is %g m from the origin (at most %g)", far, kWorldExtentM);
    return x.Error(text);
  }
  c.X_WC.matrix() = X;
  if (doc.contains("depth_scale")) {
    ELS_ASSIGN_OR_RETURN(scale, root.Field("depth_scale"));
    ELS_ASSIGN_OR_RETURN(v, scale.Number());
    if (!(v > 0 && std::isfinite(v))) return scale.Error("expected a positive number (depth units per metre)");
    file.depth_scale = v;
  }
  return file;
}

}  // namespace els
