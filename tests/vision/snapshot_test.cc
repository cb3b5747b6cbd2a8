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

}  // namespace
}  // namespace els
