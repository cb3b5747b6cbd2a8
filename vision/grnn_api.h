// Internal to vision/: the GRNN's libtorch code as one table that crosses a
// shared-module boundary. libtorch brings some 290 shared objects and half a
// second of loading, so `els` does not link it: it loads libels_grnn.so from
// its own folder on first use (grnn_loader.cc). Tests link grnn.cc directly.
#pragma once

#include <memory>

#include "vision/grnn.h"

namespace els {

inline constexpr int kGrnnApiVersion = 1;

struct GrnnApi {
  int version;
  size_t size;  // sizeof(GrnnApi) where the module was built
  StatusOr<std::unique_ptr<Grnn>> (*create)(const GrnnOptions&);
};

}  // namespace els

/// The module's one exported symbol.
extern "C" const els::GrnnApi* els_grnn_api();
