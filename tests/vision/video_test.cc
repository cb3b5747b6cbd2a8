#include "vision/video.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/temp_path.h"

namespace els {
namespace {

ImageRgb8 Frame(int width, int height, uint8_t shade) {
  ImageRgb8 image(width, height, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), shade);
  return image;
}

// The files in the video's folder: a finished video leaves no temporary.
size_t FilesIn(const std::filesystem::path& dir) {
  return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(VideoTest, WritesFramesThatDecodeBack) {
  const std::filesystem::path dir = TempPath("video_ok");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.mp4").string();
  auto video = OpenVideo(path, 10).value();
  for (int k = 0; k < 12; ++k) ASSERT_TRUE(video->Add(Frame(64, 48, static_cast<uint8_t>(20 * k))).ok());
  EXPECT_FALSE(std::filesystem::exists(path));  // not before it is finished
  ASSERT_TRUE(video->Finish().ok());
  EXPECT_EQ(video->frames(), 12);
  EXPECT_EQ(FilesIn(dir), 1u);
  const VideoInfo info = ReadVideoInfo(path).value();
  EXPECT_EQ(info.frames, 12);
  EXPECT_EQ(info.width, 64);
  EXPECT_EQ(info.height, 48);
  EXPECT_NEAR(info.fps, 10, 0.01);
}

TEST(VideoTest, AFailureLeavesTheOldFile) {
  const std::filesystem::path dir = TempPath("video_fail");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.mp4").string();
  {
    auto video = OpenVideo(path, 10).value();
    ASSERT_TRUE(video->Add(Frame(64, 48, 100)).ok());
    ASSERT_TRUE(video->Finish().ok());
  }
  {
    auto video = OpenVideo(path, 10).value();
    ASSERT_TRUE(video->Add(Frame(32, 32, 50)).ok());
    const Status wrong = video->Add(Frame(64, 48, 50));
    EXPECT_EQ(wrong.message(), path + ": frame 2 is 64x48, the video 32x32");
  }  // dropped unfinished
  EXPECT_EQ(FilesIn(dir), 1u);
  EXPECT_EQ(ReadVideoInfo(path).value().width, 64);
  auto odd = OpenVideo(path, 10).value();
  EXPECT_EQ(odd->Add(Frame(33, 32, 0)).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(odd->Finish().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(OpenVideo(path, 0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ReadVideoInfo((dir / "none.mp4").string()).status().code(), StatusCode::kNotFound);
  const std::string junk = (dir / "junk.mp4").string();
  FILE* f = std::fopen(junk.c_str(), "w");
  std::fputs("not a video", f);
  std::fclose(f);
  EXPECT_EQ(ReadVideoInfo(junk).status().code(), StatusCode::kCorrupt);
}

}  // namespace
}  // namespace els
