#include "vision/image_io.h"

#include <gtest/gtest.h>

#include "lang/base/file.h"
#include "tests/temp_path.h"

namespace els {
namespace {

std::string Temp(const char* name) { return TempPath(std::string("els_image_io_test_") + name).string(); }

TEST(ImageIoTest, RgbRoundTripsExactly) {
  ImageRgb8 image(7, 5, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(i * 37);
  ASSERT_TRUE(WriteRgbPng(image, Temp("rgb.png")).ok());
  StatusOr<ImageRgb8> back = ReadRgbPng(Temp("rgb.png"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->pixels, image.pixels);
}

TEST(ImageIoTest, DepthIsStoredInMillimetres) {
  ImageDepth depth(3, 1, 1);
  depth.at(0, 0) = 1.2344f;
  depth.at(1, 0) = 0;       // no depth
  depth.at(2, 0) = 80.0f;   // beyond 65.535 m: clipped to no depth
  ASSERT_TRUE(WriteDepthPng(depth, Temp("depth.png")).ok());
  StatusOr<ImageDepth> back = ReadDepth(Temp("depth.png"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_FLOAT_EQ(back->at(0, 0), 1.234f);
  EXPECT_EQ(back->at(1, 0), 0);
  EXPECT_EQ(back->at(2, 0), 0);
}

TEST(ImageIoTest, ExrDepthIsFloatMetresExactly) {
  ImageDepth depth(3, 2, 1);
  depth.at(0, 0) = 1.2344f;
  depth.at(1, 0) = 0;      // no depth
  depth.at(2, 1) = 80.5f;  // no 65.535 m limit
  ASSERT_TRUE(WriteDepthExr(depth, Temp("depth.exr")).ok());
  StatusOr<ImageDepth> back = ReadDepth(Temp("depth.exr"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->pixels, depth.pixels);
  // A PNG under an EXR name is refused, and says so.
  ASSERT_TRUE(WriteDepthPng(depth, Temp("png.exr")).ok());
  EXPECT_FALSE(ReadDepth(Temp("png.exr")).ok());
}

TEST(ImageIoTest, AColourImageIsNotADepthMap) {
  ASSERT_TRUE(WriteRgbPng(ImageRgb8(4, 4, 3), Temp("rgb4.png")).ok());
  StatusOr<ImageDepth> d = ReadDepth(Temp("rgb4.png"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.status().message(),
            Temp("rgb4.png") + ": depth must be a 16-bit single-channel image, got 8-bit with 3 channels");
}

TEST(ImageIoTest, CorruptAndMissingFilesAreNamed) {
  ASSERT_TRUE(WriteFile(Temp("bad.png"), "\x89PNG not really").ok());
  StatusOr<ImageRgb8> bad = ReadRgbPng(Temp("bad.png"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), StatusCode::kCorrupt);
  EXPECT_EQ(bad.status().message(), Temp("bad.png") + ": not a PNG, JPEG or EXR image");
  // A whole header, a body cut short.
  ASSERT_TRUE(WriteRgbPng(ImageRgb8(8, 8, 3), Temp("cut.png")).ok());
  ASSERT_TRUE(WriteFile(Temp("cut.png"), ReadFile(Temp("cut.png")).value().substr(0, 40)).ok());
  EXPECT_EQ(ReadRgbPng(Temp("cut.png")).status().message(),
            Temp("cut.png") + ": not a readable image (corrupt or not PNG/JPEG/EXR)");
  EXPECT_EQ(ReadMaskPng("/nonexistent.png").status().code(), StatusCode::kNotFound);
  EXPECT_EQ(WriteMaskPng(ImageMask(2, 2, 1), "/nonexistent/dir/m.png").code(), StatusCode::kIoError);
}

}  // namespace
}  // namespace els
