// The entry point of libels_media.so (see media.h).
#include "vision/media.h"

#include "vision/image_io.h"
#include "vision/snapshot.h"
#include "vision/video.h"

extern "C" __attribute__((visibility("default"))) const els::MediaApi* els_media_api() {
  static const els::MediaApi api = {
      els::kMediaApiVersion, sizeof(els::MediaApi), els::CreateRenderer, els::WriteRgbPng,
      els::WriteDepthPng,    els::WriteMaskPng,     els::WriteDepthExr,  els::ReadRgbPng,     els::ReadDepth,
      els::ReadMaskPng,      els::EncodeRgbPng,     els::ContactSheet,   els::OpenVideo,      els::ReadVideoInfo};
  return &api;
}
