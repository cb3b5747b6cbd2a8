// Grnn::Create forwarded to libels_grnn.so, loaded beside the executable on
// first use (see grnn_api.h).
#include <dlfcn.h>
#include <unistd.h>

#include <climits>

#include "vision/grnn_api.h"

namespace els {
namespace {

StatusOr<const GrnnApi*> LoadModule() {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return Internal("cannot find the running executable (/proc/self/exe)");
  std::string path(exe, static_cast<size_t>(n));
  path = path.substr(0, path.rfind('/') + 1) + "libels_grnn.so";
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) return Internal("cannot load the learned lifting module (libtorch): " + std::string(dlerror()));
  auto entry = reinterpret_cast<const GrnnApi* (*)()>(dlsym(module, "els_grnn_api"));
  if (entry == nullptr) return Internal(path + " has no els_grnn_api: " + std::string(dlerror()));
  const GrnnApi* api = entry();
  if (api->version != kGrnnApiVersion || api->size != sizeof(GrnnApi))
    return Internal(path + " was built from other sources than this els; rebuild both");
  return api;  // never unloaded: the models it made live until exit
}

}  // namespace

StatusOr<std::unique_ptr<Grnn>> Grnn::Create(const GrnnOptions& options) {
  static const StatusOr<const GrnnApi*> api = LoadModule();
  if (!api.ok()) return api.status();
  return (*api)->create(options);
}

}  // namespace els
