// Videos of rendered frames through OpenCV's video writer (FFmpeg): MP4,
// MPEG-4 part 2 ("mp4v"). A video is written under a temporary name in its
// folder and renamed over `path` when finished: a failure leaves the old
// file; a kill may leave the temporary (".NAME.XXXXXX.mp4") beside it.
#pragma once

#include <memory>
#include <string>

#include "lang/base/status.h"
#include "vision/image.h"

namespace els {

class VideoSink {
 public:
  virtual ~VideoSink() = default;  // unfinished: the temporary is removed, `path` untouched
  /// Every frame the size of the first (even width and height).
  virtual Status Add(const ImageRgb8& frame) = 0;
  /// Closes the video and renames it into place; at least one frame.
  virtual Status Finish() = 0;
  virtual int frames() const = 0;
};

/// A video to `path` at `fps` frames a second; nothing is written until the
/// first frame.
StatusOr<std::unique_ptr<VideoSink>> OpenVideo(const std::string& path, double fps);

struct VideoInfo {
  int frames = 0;  // decoded, one by one
  int width = 0, height = 0;
  double fps = 0;
};

/// Decodes every frame of the video at `path`.
StatusOr<VideoInfo> ReadVideoInfo(const std::string& path);

}  // namespace els
