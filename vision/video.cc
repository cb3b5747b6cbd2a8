#include "vision/video.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "lang/base/file.h"

namespace els {
namespace {

// FFmpeg's own messages go to stderr unless told; ours say what failed.
void QuietFfmpeg() { setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0); }

class Mp4Sink final : public VideoSink {
 public:
  Mp4Sink(std::string path, double fps) : path_(std::move(path)), fps_(fps) {}
  ~Mp4Sink() override {
    if (!temp_.empty()) {
      writer_.release();
      unlink(temp_.c_str());
    }
  }

  Status Add(const ImageRgb8& frame) override {
    if (frames_ == 0) ELS_RETURN_IF_ERROR(Open(frame.width, frame.height));
    if (frame.width != width_ || frame.height != height_)
      return InvalidArgument(InFile(path_, "frame " + std::to_string(frames_ + 1) + " is " + Size(frame.width, frame.height) +
                                               ", the video " + Size(width_, height_)));
    cv::cvtColor(cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.pixels.data())), bgr_,
                 cv::COLOR_RGB2BGR);
    try {
      writer_.write(bgr_);
    } catch (const cv::Exception& e) {
      return IoError(InFile(path_, std::string("video encoding failed: ") + e.what()));
    }
    ++frames_;
    return Status::Ok();
  }

  Status Finish() override {
    if (frames_ == 0) return FailedPrecondition(InFile(path_, "a video needs one frame or more"));
    writer_.release();
    if (std::rename(temp_.c_str(), path_.c_str()) != 0)
      return IoError(InFile(path_, std::string("cannot rename the finished video into place: ") + std::strerror(errno)));
    temp_.clear();
    return Status::Ok();
  }

  int frames() const override { return frames_; }

 private:
  static std::string Size(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

  Status Open(int width, int height) {
    if (width < 2 || height < 2 || width % 2 || height % 2)
      return InvalidArgument(InFile(path_, "a video's frames need an even width and height, not " + Size(width, height)));
    ELS_RETURN_IF_ERROR(CheckWritable(path_));
    const std::filesystem::path p(path_);
    std::string name = (p.parent_path() / ("." + p.filename().string() + ".XXXXXX.mp4")).string();
    const int fd = mkstemps(name.data(), 4);
    if (fd < 0) return IoError(InFile(path_, std::string("cannot make a temporary file: ") + std::strerror(errno)));
    const mode_t mask = umask(0);  // the mode a new file would have
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    close(fd);
    temp_ = name;
    QuietFfmpeg();
    try {
      if (!writer_.open(temp_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, cv::Size(width, height)))
        return IoError(InFile(path_, "OpenCV's FFmpeg writer cannot open an MP4 video here"));
    } catch (const cv::Exception& e) {
      return IoError(InFile(path_, std::string("OpenCV's FFmpeg writer failed: ") + e.what()));
    }
    width_ = width;
    height_ = height;
    return Status::Ok();
  }

  std::string path_, temp_;
  double fps_;
  int width_ = 0, height_ = 0, frames_ = 0;
  cv::VideoWriter writer_;
  cv::Mat bgr_;
};

}  // namespace

StatusOr<std::unique_ptr<VideoSink>> OpenVideo(const std::string& path, double fps) {
  if (!(fps > 0 && fps <= 240)) return InvalidArgument(InFile(path, "a video's rate is 0 to 240 frames a second"));
  return std::unique_ptr<VideoSink>(std::make_unique<Mp4Sink>(path, fps));
}

StatusOr<VideoInfo> ReadVideoInfo(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return NotFound(InFile(path, "no such video file"));
  VideoInfo info;
  QuietFfmpeg();
  try {
    cv::VideoCapture capture(path, cv::CAP_FFMPEG);
    if (!capture.isOpened()) return Corrupt(InFile(path, "OpenCV's FFmpeg reader cannot open it as a video"));
    info.fps = capture.get(cv::CAP_PROP_FPS);
    cv::Mat frame;
    while (capture.read(frame)) {
      if (info.frames == 0) info.width = frame.cols, info.height = frame.rows;
      ++info.frames;
    }
  } catch (const cv::Exception& e) {
    return Corrupt(InFile(path, std::string("not a readable video: ") + e.what()));
  }
  if (info.frames == 0) return Corrupt(InFile(path, "no frame decodes"));
  return info;
}

}  // namespace els
