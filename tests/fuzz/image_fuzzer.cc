// The image loader (header check, then OpenCV's PNG, JPEG and EXR decoders)
// on a file of the fuzzer's bytes: no crash, leak or hang, and nothing past
// the pixel cap is decoded. Headers of more than 256 x 256 pixels are only
// checked, not decoded, so that each run stays short.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "tests/fuzz/fuzz.h"
#include "vision/image_header.h"
#include "vision/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    char name[] = "/tmp/els_image_fuzzer.XXXXXX";
    return std::string(mkdtemp(name));
  }();
  const std::string_view bytes = els::fuzz::Text(data, size);
  els::StatusOr<els::ImageExtent> extent = els::CheckImageHeader(bytes, "f");
  if (extent.ok() && static_cast<long long>(extent->width) * extent->height > 256 * 256) return 0;
  for (const char* name : {"/f.png", "/f.exr"}) {
    const std::string path = dir + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");  // not WriteFile: no fsync per input
    if (f == nullptr) continue;
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    if (els::StatusOr<els::ImageRgb8> rgb = els::ReadRgbPng(path); rgb.ok())
      els::fuzz::Require(static_cast<long long>(rgb->width) * rgb->height <= els::kMaxImagePixels);
    (void)els::ReadDepth(path);
    (void)els::ReadMaskPng(path);
  }
  return 0;
}
