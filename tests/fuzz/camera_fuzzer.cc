// The camera reader: no crash, leak or hang; a camera it accepts writes out
// and reads back.
#include "tests/fuzz/fuzz.h"
#include "vision/camera.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  els::StatusOr<els::CameraFile> file = els::CameraFromJson(els::fuzz::Text(data, size), "f.json");
  if (file.ok()) {
    const std::string text = els::CameraToJson(file->camera, file->depth_scale);
    els::fuzz::Require(els::CameraFromJson(text, "back.json").ok());
  }
  return 0;
}
