// The OpenCV and OSMesa functions of vision/, forwarded to libels_media.so,
// which is loaded beside the executable on first use (see media.h).
#include "vision/image_io.h"
#include "vision/media.h"
#include "vision/module_loader.h"
#include "vision/snapshot.h"
#include "vision/video.h"

namespace els {
namespace {

StatusOr<const MediaApi*> Load() {
  ELS_ASSIGN_OR_RETURN(entry, OpenBesideExecutable("libels_media.so", "els_media_api", "rendering and image module"));
  const MediaApi* api = reinterpret_cast<const MediaApi* (*)()>(entry)();
  if (api->version != kMediaApiVersion || api->size != sizeof(MediaApi))
    return Internal("libels_media.so was built from other sources than this els; rebuild both");
  return api;  // never unloaded: renderers it made live until exit
}

// Loaded once, on the first call; a failure is reported by every call.
const StatusOr<const MediaApi*>& Api() {
  static const StatusOr<const MediaApi*> api = Load();
  return api;
}

}  // namespace

#define ELS_FORWARD(call)                      \
  const auto& api = Api();                     \
  if (!api.ok()) return api.status();          \
  return (*api)->call

StatusOr<std::unique_ptr<Renderer>> CreateRenderer() { ELS_FORWARD(create_renderer()); }
Status WriteRgbPng(const ImageRgb8& image, const std::string& path) { ELS_FORWARD(write_rgb_png(image, path)); }
Status WriteDepthPng(const ImageDepth& depth, const std::string& path, double scale) {
  ELS_FORWARD(write_depth_png(depth, path, scale));
}
Status WriteMaskPng(const ImageMask& mask, const std::string& path) { ELS_FORWARD(write_mask_png(mask, path)); }
Status WriteDepthExr(const ImageDepth& depth, const std::string& path) { ELS_FORWARD(write_depth_exr(depth, path)); }
StatusOr<ImageRgb8> ReadRgbPng(const std::string& path, ImageExtent expected, const std::string& from) {
  ELS_FORWARD(read_rgb_png(path, expected, from));
}
StatusOr<ImageDepth> ReadDepth(const std::string& path, double scale, ImageExtent expected, const std::string& from) {
  ELS_FORWARD(read_depth(path, scale, expected, from));
}
StatusOr<ImageMask> ReadMaskPng(const std::string& path, ImageExtent expected, const std::string& from) {
  ELS_FORWARD(read_mask_png(path, expected, from));
}
StatusOr<std::string> EncodeRgbPng(const ImageRgb8& image) { ELS_FORWARD(encode_rgb_png(image)); }
StatusOr<ImageRgb8> ContactSheet(const std::vector<ImageRgb8>& tiles, const std::vector<std::string>& labels) {
  ELS_FORWARD(contact_sheet(tiles, labels));
}
StatusOr<std::unique_ptr<VideoSink>> OpenVideo(const std::string& path, double fps) { ELS_FORWARD(open_video(path, fps)); }
StatusOr<VideoInfo> ReadVideoInfo(const std::string& path) { ELS_FORWARD(read_video_info(path)); }

}  // namespace els
