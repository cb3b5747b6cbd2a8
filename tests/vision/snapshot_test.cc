#include "vision/snapshot.h"

#include <gtest/gtest.h>

namespace els {
namespace {

TEST(SnapshotTest, ContactSheetTilesInASquareishGrid) {
  std::vector<ImageRgb8> tiles;
  for (int i = 0; i < 5; ++i) tiles.emplace_back(10, 8, 3, static_cast<uint8_t>(40 * i));
  const ImageRgb8 sheet = ContactSheet(tiles, {}).value();
  EXPECT_EQ(sheet.width, 30);
  EXPECT_EQ(sheet.height, 16);
  EXPECT_EQ(sheet.at(15, 3, 0), 40);   // second tile
  EXPECT_EQ(sheet.at(15, 12, 0), 160); // fifth tile, second row
  EXPECT_EQ(sheet.at(25, 12, 0), 255); // empty cell stays white
}

TEST(SnapshotTest, NoTilesIsAnError) { EXPECT_FALSE(ContactSheet({}, {}).ok()); }

TEST(SnapshotTest, LabelsAreDrawn) {
  std::vector<ImageRgb8> tiles = {ImageRgb8(200, 100, 3, 128)};
  const ImageRgb8 plain = ContactSheet(tiles, {}).value();
  const ImageRgb8 labelled = ContactSheet(tiles, {"az 0 el 20"}).value();
  EXPECT_NE(plain.pixels, labelled.pixels);
}

TEST(SnapshotTest, FramingCentresOnTheObjects) {
  Scene scene({MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 2, 2, 0),
               MakeObject(Shape::kCube, Color::kRed, SizeClass::kLarge, Material::kRubber, 4, 2, 0)});
  const Framing f = FrameScene(scene, 4.0 / 3.0);
  EXPECT_NEAR(f.target.x(), 3, 1e-9);
  EXPECT_NEAR(f.target.y(), 2, 1e-9);
  EXPECT_GT(f.distance_m, 2);
}

TEST(DrawBoxTest, EdgesLandOnTheProjectedCorners) {
  const Camera camera = CameraForView({30, 40}, Eigen::Vector3d::Zero(), 10, 160, 120);
  ImageRgb8 image(160, 120, 3, 0);
  const Box box{{0.5, -0.2, 0.35}, {0.35, 0.35, 0.35}, 0.3};
  DrawBox(image, box, camera, {40, 255, 40});
  int green = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) green += image.at(x, y, 1) == 255;
  EXPECT_GT(green, 100);
  for (const Eigen::Vector3d& corner : box.Corners()) {
    const Eigen::Vector3d p = camera.Project(corner);
    EXPECT_EQ(image.at(static_cast<int>(p.x()), static_cast<int>(p.y()), 1), 255);
  }
  EXPECT_EQ(image.at(2, 2, 1), 0);  // far from the box
}

}  // namespace
}  // namespace els
