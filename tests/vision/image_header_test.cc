#include "vision/image_header.h"

#include <gtest/gtest.h>

#include "lang/base/file.h"
#include "tests/temp_path.h"
#include "vision/image_io.h"

namespace els {
namespace {

std::string Temp(const char* name) { return TempPath(std::string("els_image_header_test_") + name).string(); }

// A PNG's first 24 bytes: signature, IHDR length and type, width, height.
std::string PngHeader(uint32_t width, uint32_t height) {
  std::string b("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) b.push_back(static_cast<char>(v >> shift & 0xFF));
  return b + std::string("\x08\x02\0\0\0", 5);
}

TEST(ImageHeaderTest, ReadsTheExtentOfWrittenPngAndExr) {
  ASSERT_TRUE(WriteRgbPng(ImageRgb8(7, 5, 3), Temp("a.png")).ok());
  ASSERT_TRUE(WriteDepthExr(ImageDepth(9, 4, 1), Temp("a.exr")).ok());
  StatusOr<ImageExtent> png = CheckImageHeader(ReadFile(Temp("a.png")).value(), "a.png");
  ASSERT_TRUE(png.ok()) << png.status().message();
  EXPECT_EQ(*png, (ImageExtent{7, 5}));
  StatusOr<ImageExtent> exr = CheckImageHeader(ReadFile(Temp("a.exr")).value(), "a.exr");
  ASSERT_TRUE(exr.ok()) << exr.status().message();
  EXPECT_EQ(*exr, (ImageExtent{9, 4}));
}

TEST(ImageHeaderTest, ReadsAJpegsStartOfFrameAfterOtherSegments) {
  const std::string jpeg("\xFF\xD8"
                         "\xFF\xE0\x00\x06JFIF"  // APP0, 4 bytes of payload
                         "\xFF\xC0\x00\x11\x08\x01\x2C\x02\x80\x03",  // SOF0: 8 bits, 300 high, 640 wide
                         20);
  StatusOr<ImageExtent> extent = CheckImageHeader(jpeg, "a.jpg");
  ASSERT_TRUE(extent.ok()) << extent.status().message();
  EXPECT_EQ(*extent, (ImageExtent{640, 300}));
}

TEST(ImageHeaderTest, RefusesHugeOrUnexpectedExtentsBeforeDecoding) {
  const Status huge = CheckImageHeader(PngHeader(20000, 20000), "big.png").status();
  EXPECT_EQ(huge.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(huge.message(), "big.png: 20000x20000 pixels; at most 16777216 (4096x4096) are read");
  const Status other = CheckImageHeader(PngHeader(320, 240), "a.png", {160, 120}, "cam.json").status();
  EXPECT_EQ(other.message(), "a.png: 320x240, but cam.json is for 160x120 images");
  EXPECT_TRUE(CheckImageHeader(PngHeader(160, 120), "a.png", {160, 120}, "cam.json").ok());
}

// The fuzzer's find: an attribute after dataWindow that declares 1.6 GB,
// which OpenEXR allocates and clears before reading it.
TEST(ImageHeaderTest, AnExrAttributePastTheEndOfTheFileIsRefused) {
  const std::string path = std::string(ELS_SOURCE_DIR) + "/tests/fuzz/corpus/image/exr_huge_attribute.exr";
  EXPECT_EQ(CheckImageHeader(ReadFile(path).value(), "f.exr").status().message(),
            "f.exr: a corrupt EXR image: no readable size in its header");
  ASSERT_TRUE(WriteDepthExr(ImageDepth(9, 4, 1), Temp("whole.exr")).ok());
  const std::string whole = ReadFile(Temp("whole.exr")).value();
  EXPECT_TRUE(CheckImageHeader(whole, "a.exr").ok());
  EXPECT_FALSE(CheckImageHeader(whole.substr(0, 200), "a.exr").ok()) << "a header cut short";
}

TEST(ImageHeaderTest, NamesEmptyForeignAndCutShortFiles) {
  EXPECT_EQ(CheckImageHeader("", "e.png").status().message(), "e.png: empty file (0 bytes), not an image");
  EXPECT_EQ(CheckImageHeader("GIF89a....", "g.png").status().message(), "g.png: not a PNG, JPEG or EXR image");
  EXPECT_EQ(CheckImageHeader(PngHeader(4, 4).substr(0, 20), "t.png").status().message(),
            "t.png: a corrupt PNG image: no readable size in its header");
  EXPECT_EQ(CheckImageHeader(PngHeader(0, 4), "z.png").status().code(), StatusCode::kCorrupt);
  EXPECT_EQ(CheckImageHeader(std::string("\xFF\xD8\xFF\xE0\x00\x10", 6), "t.jpg").status().message(),
            "t.jpg: a corrupt JPEG image: no readable size in its header");
}

}  // namespace
}  // namespace els
