#include "lang/base/file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace els {

std::string InFile(const std::string& path, std::string_view message) {
  std::string text = path;
  text.append(": ").append(message);
  return text;
}

StatusOr<std::string> ReadFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    const int err = errno;
    std::string reason = std::strerror(err);
    if (err == ENOENT) return NotFound(InFile(path, "cannot open: " + reason));
    return IoError(InFile(path, "cannot open: " + reason));
  }
  std::string contents;
  char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) contents.append(buffer, n);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) return IoError(InFile(path, std::string("cannot read: ") + std::strerror(err)));
  return contents;
}

Status WriteFile(const std::string& path, std::string_view contents) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno)));
  const bool wrote = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !wrote)
    return IoError(InFile(path, std::string("cannot write: ") + std::strerror(err)));
  return Status::Ok();
}

}  // namespace els
