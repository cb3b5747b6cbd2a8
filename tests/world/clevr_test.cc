#include "world/clevr.h"

#include <gtest/gtest.h>

#include <cmath>

namespace els {
namespace {

// Two objects, the second two units "behind" the first in CLEVR's own axes.
std::string TwoObjectFile() {
  const double bx = -0.754490315914154, by = 0.6563112735748291;
  char text[2048];
  std::snprintf(text, sizeof text, R"({"info": {}, "scenes": [{"image_index": 0,
    "directions": {"behind": [%.17g, %.17g, 0], "left": [%.17g, %.17g, 0]},
    "objects": [
      {"shape": "cube", "color": "blue", "size": "large", "material": "rubber",
       "3d_coords": [1.0, -1.0, 0.7], "rotation": 10.0, "pixel_coords": [1, 2, 3]},
      {"shape": "sphere", "color": "red", "size": "small", "material": "metal",
       "3d_coords": [%.17g, %.17g, 0.35], "rotation": 0.0, "pixel_coords": [1, 2, 3]}]}]})",
                bx, by, -by, bx, 1.0 + 2 * bx, -1.0 + 2 * by);
  return text;
}

TEST(ClevrTest, TurnsClevrBehindOntoPlusY) {
  StatusOr<Scene> scene = ClevrSceneFromJson(TwoObjectFile(), "clevr.json", 0);
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  ASSERT_EQ(scene->size(), 2u);
  const Eigen::Vector3d d = scene->object(1).box.center - scene->object(0).box.center;
  EXPECT_NEAR(d.x(), 0, 1e-6);
  EXPECT_NEAR(d.y(), 2, 1e-6);
  EXPECT_EQ(scene->object(0).shape, Shape::kCube);
  EXPECT_EQ(scene->object(1).material, Material::kMetal);
  // Objects stand on the ground; distances from the origin are kept.
  EXPECT_DOUBLE_EQ(scene->object(0).box.center.z(), 0.7);
  EXPECT_NEAR(scene->object(0).box.center.head<2>().norm(), std::sqrt(2.0), 1e-9);
}

TEST(ClevrTest, MissingIndexSaysHowManyScenesThereAre) {
  StatusOr<Scene> scene = ClevrSceneFromJson(TwoObjectFile(), "clevr.json", 3);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(scene.status().message(), "clevr.json: no scene at index 3; the file has 1 scene (0..0)");
}

TEST(ClevrTest, WrongAttributeNamesThePath) {
  std::string text = TwoObjectFile();
  text.replace(text.find("\"sphere\""), 8, "\"pyramid\"");
  StatusOr<Scene> scene = ClevrSceneFromJson(text, "clevr.json", 0);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.status().message(),
            "clevr.json: scenes[0].objects[1].shape: expected \"cube\", \"sphere\", \"cylinder\" or \"bowl\", "
            "got \"pyramid\"");
}

}  // namespace
}  // namespace els
