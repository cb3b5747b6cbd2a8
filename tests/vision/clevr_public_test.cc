// Renders the five public CLEVR scenes (../shared/eval/clevr_public, made by
// the official CLEVR generator in Blender) from their own cameras and
// compares our depth with theirs, object by object. This checks the CLEVR
// import (axes, sizes), the camera conventions and the renderer against
// images nobody on this project made. Skipped where that data is absent.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "lang/base/file.h"
#include "vision/camera.h"
#include "vision/image_io.h"
#include "vision/renderer.h"
#include "world/clevr.h"

namespace els {
namespace {

std::string EvalDir() {
  const char* env = std::getenv("ELS_EVAL_DIR");
  return env ? env : std::string(ELS_SOURCE_DIR) + "/../shared/eval";
}

TEST(ClevrPublicTest, OurDepthMatchesClevrsForEveryObject) {
  const std::string dir = EvalDir() + "/clevr_public/";
  if (!std::filesystem::exists(dir + "scenes.json")) GTEST_SKIP() << "no public CLEVR data at " << dir;
  const std::string text = ReadFile(dir + "scenes.json").value();
  const nlohmann::json doc = nlohmann::json::parse(text);
  std::unique_ptr<Renderer> renderer = CreateRenderer().value();
  int objects = 0, within_1cm = 0;
  for (size_t index = 0; index < doc["scenes"].size(); ++index) {
    const Scene scene = ClevrSceneFromJson(text, "scenes.json", static_cast<int>(index)).value();
    const auto& behind = doc["scenes"][index]["directions"]["behind"];
    const double turn = std::numbers::pi / 2 - std::atan2(behind[1].get<double>(), behind[0].get<double>());
    char stem[24];
    std::snprintf(stem, sizeof stem, "%06zu", index);
    const std::string camera_path = dir + stem + "_camera.json";
    const CameraFile file = CameraFromJson(ReadFile(camera_path).value(), camera_path).value();
    Camera camera = FromBlenderPixels(file.camera);
    // Their world is CLEVR's; ours is turned so that "behind" is +y.
    camera.X_WC = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * file.camera.X_WC;
    const ImageDepth theirs = ReadDepth(dir + stem + "_depth.png", file.depth_scale).value();
    Frame ours;
    ASSERT_TRUE(renderer->Render(scene, camera, ours).ok());
    for (size_t i = 0; i < scene.size(); ++i) {
      std::vector<double> diff;
      for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
          if (ours.mask.at(x, y) == i + 1 && theirs.at(x, y) > 0) diff.push_back(ours.depth.at(x, y) - theirs.at(x, y));
      if (diff.size() < 100) continue;  // hidden behind others
      std::nth_element(diff.begin(), diff.begin() + diff.size() / 2, diff.end());
      const double median = std::abs(diff[diff.size() / 2]);
      EXPECT_LT(median, 0.04) << "scene " << index << ", " << scene.object(i).Description();
      ++objects;
      if (median < 0.01) ++within_1cm;
    }
  }
  // Their floor lies 3-5 cm nearer the cameras than z = 0, so objects seen
  // mostly against the floor's edge agree less well; most agree to mm.
  EXPECT_GE(objects, 35);
  EXPECT_GE(within_1cm, objects * 9 / 10);
}

// CLEVR's pixel_coords are Blender's projections of 3d_coords, rounded:
// where K, made OpenCV's, puts a point, plus the half pixel Blender's
// centres lie on. (Read as OpenCV's, 26 of the 78 coordinates agree.)
TEST(ClevrPublicTest, TheirCamerasPutPixelCentresAtHalves) {
  const std::string dir = EvalDir() + "/clevr_public/";
  if (!std::filesystem::exists(dir + "scenes.json")) GTEST_SKIP() << "no public CLEVR data at " << dir;
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(dir + "scenes.json").value());
  int agree = 0, coordinates = 0;
  for (size_t index = 0; index < doc["scenes"].size(); ++index) {
    char stem[40];
    std::snprintf(stem, sizeof stem, "%06zu_camera.json", index);
    const Camera camera = FromBlenderPixels(CameraFromJson(ReadFile(dir + stem).value(), stem).value().camera);
    for (const nlohmann::json& o : doc["scenes"][index]["objects"]) {
      const Eigen::Vector3d p(o["3d_coords"][0], o["3d_coords"][1], o["3d_coords"][2]);
      const Eigen::Vector3d uv = camera.Project(p);
      agree += std::lround(uv.x() + 0.5) == o["pixel_coords"][0].get<long>();
      agree += std::lround(uv.y() + 0.5) == o["pixel_coords"][1].get<long>();
      coordinates += 2;
    }
  }
  EXPECT_EQ(coordinates, 78);
  EXPECT_EQ(agree, coordinates);
}

}  // namespace
}  // namespace els
