#include "vision/module_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

namespace els {

StatusOr<void*> OpenBesideExecutable(const std::string& file, const char* symbol, std::string_view what) {
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return Internal("cannot find the running executable (/proc/self/exe)");
  std::string path(exe, static_cast<size_t>(n));
  path = path.substr(0, path.rfind('/') + 1) + file;
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) return Internal("cannot load the " + std::string(what) + ": " + std::string(dlerror()));
  void* entry = dlsym(module, symbol);
  if (entry == nullptr) return Internal(path + " has no " + symbol + ": " + std::string(dlerror()));
  return entry;
}

}  // namespace els
