// Grnn::Create forwarded to libels_grnn.so, loaded beside the executable on
// first use (see grnn_api.h).
#include "vision/grnn_api.h"
#include "vision/module_loader.h"

namespace els {
namespace {

StatusOr<const GrnnApi*> LoadModule() {
  ELS_ASSIGN_OR_RETURN(entry, OpenBesideExecutable("libels_grnn.so", "els_grnn_api", "learned lifting module (libtorch)"));
  const GrnnApi* api = reinterpret_cast<const GrnnApi* (*)()>(entry)();
  if (api->version != kGrnnApiVersion || api->size != sizeof(GrnnApi))
    return Internal("libels_grnn.so was built from other sources than this els; rebuild both");
  return api;  // never unloaded: the models it made live until exit
}

}  // namespace

StatusOr<std::unique_ptr<Grnn>> Grnn::Create(const GrnnOptions& options) {
  static const StatusOr<const GrnnApi*> api = LoadModule();
  if (!api.ok()) return api.status();
  return (*api)->create(options);
}

}  // namespace els
