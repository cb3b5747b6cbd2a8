#include "vision/camera.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace els {
namespace {

TEST(CameraTest, AzimuthZeroIsTheReferenceViewer) {
  const Camera c = CameraForView({0, 0}, Eigen::Vector3d(0, 0, 1), 10, 320, 240);
  EXPECT_TRUE(c.X_WC.translation().isApprox(Eigen::Vector3d(0, -10, 1)));
  // Optical axis along +y, image x to the right (+x), image y down (-z).
  EXPECT_TRUE(c.X_WC.linear().col(2).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(c.X_WC.linear().col(0).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(c.X_WC.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));
  // A point to the left (-x) appears left of the centre.
  EXPECT_LT(c.Project(Eigen::Vector3d(-1, 0, 1)).x(), c.cx);
  EXPECT_NEAR(c.Project(Eigen::Vector3d(0, 0, 1)).z(), 10, 1e-12);
}

TEST(CameraTest, ViewsCircleTheTargetAtTheGivenDistance) {
  const Eigen::Vector3d target(1, 2, 0);
  for (double az : {0.0, 45.0, 90.0, 200.0}) {
    for (double el : {12.0, 20.0, 40.0, 60.0}) {
      const Camera c = CameraForView({az, el}, target, 7, 64, 48);
      EXPECT_NEAR((c.X_WC.translation() - target).norm(), 7, 1e-9);
      EXPECT_NEAR(c.X_WC.translation().z(), 7 * std::sin(el * M_PI / 180), 1e-9);
      const Eigen::Vector3d uv = c.Project(target);
      EXPECT_NEAR(uv.x(), c.cx, 1e-9);
      EXPECT_NEAR(uv.y(), c.cy, 1e-9);
      EXPECT_TRUE((c.X_WC.linear().transpose() * c.X_WC.linear()).isIdentity(1e-12));
    }
  }
  // Azimuth 90 looks along -x.
  EXPECT_TRUE(CameraForView({90, 0}, target, 7, 64, 48).X_WC.linear().col(2).isApprox(Eigen::Vector3d(-1, 0, 0)));
}

TEST(CameraTest, ElevationMustBeBelowVertical) {
  EXPECT_TRUE(CheckView({0, 0}).ok());
  EXPECT_EQ(CheckView({0, 95}).message(), "elevation must be in [0, 90) degrees, got 95");
  EXPECT_EQ(CheckView({1e308, 30}).message(), "azimuth must be in [-360, 360] degrees, got 1e+308");
  EXPECT_FALSE(CheckView({0, -1}).ok());
}

TEST(CameraTest, JsonHasTheLoadFormat) {
  const Camera c = CameraForView({30, 40}, Eigen::Vector3d::Zero(), 9, 320, 240);
  const nlohmann::json j = nlohmann::json::parse(CameraToJson(c, 1000));
  EXPECT_EQ(j["width"], 320);
  EXPECT_EQ(j["height"], 240);
  EXPECT_EQ(j["depth_scale"], 1000);
  EXPECT_DOUBLE_EQ(j["K"][0][0].get<double>(), c.fx);
  EXPECT_DOUBLE_EQ(j["K"][1][2].get<double>(), c.cy);
  EXPECT_DOUBLE_EQ(j["K"][2][2].get<double>(), 1.0);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      EXPECT_DOUBLE_EQ(j["world_from_camera"][r][k].get<double>(), c.X_WC.matrix()(r, k));
}

}  // namespace
}  // namespace els
