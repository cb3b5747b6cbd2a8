// The entry point of libels_grnn.so (see grnn_api.h).
#include "vision/grnn_api.h"

extern "C" __attribute__((visibility("default"))) const els::GrnnApi* els_grnn_api() {
  static const els::GrnnApi api = {els::kGrnnApiVersion, sizeof(els::GrnnApi), els::Grnn::Create};
  return &api;
}
