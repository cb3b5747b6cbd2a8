// Internal to vision/: the functions that need OpenCV or OSMesa, as one
// table that crosses a shared-module boundary.
//
// Those two libraries bring some 150 shared objects with them and cost the
// shell 150 ms of start-up, so `els` does not link them: it loads the module
// libels_media.so (built from the same sources) on first use, through
// media_loader.cc. Tests and benchmarks link the functions directly.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lang/base/status.h"
#include "vision/image.h"
#include "vision/image_header.h"
#include "vision/renderer.h"
#include "vision/video.h"

namespace els {

inline constexpr int kMediaApiVersion = 5;

struct MediaApi {
  int version;
  size_t size;  // sizeof(MediaApi) where the module was built
  StatusOr<std::unique_ptr<Renderer>> (*create_renderer)();
  Status (*write_rgb_png)(const ImageRgb8&, const std::string&);
  Status (*write_depth_png)(const ImageDepth&, const std::string&, double);
  Status (*write_mask_png)(const ImageMask&, const std::string&);
  Status (*write_depth_exr)(const ImageDepth&, const std::string&);
  StatusOr<ImageRgb8> (*read_rgb_png)(const std::string&, ImageExtent, const std::string&);
  StatusOr<ImageDepth> (*read_depth)(const std::string&, double, ImageExtent, const std::string&);
  StatusOr<ImageMask> (*read_mask_png)(const std::string&, ImageExtent, const std::string&);
  StatusOr<std::string> (*encode_rgb_png)(const ImageRgb8&);
  StatusOr<ImageRgb8> (*contact_sheet)(const std::vector<ImageRgb8>&, const std::vector<std::string>&);
  StatusOr<std::unique_ptr<VideoSink>> (*open_video)(const std::string&, double);
  StatusOr<VideoInfo> (*read_video_info)(const std::string&);
};

}  // namespace els

/// The module's one exported symbol.
extern "C" const els::MediaApi* els_media_api();
