#include "lang/base/file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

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

namespace {

// Writes `contents` to `target`; errors name `path`, the file the caller asked for.
Status WriteTo(const std::string& target, const std::string& path, std::string_view contents) {
  std::FILE* f = std::fopen(target.c_str(), "wb");
  if (f == nullptr) return IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno)));
  const bool wrote = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() && std::fflush(f) == 0;
  const int err = errno;
  if (std::fclose(f) != 0 || !wrote)
    return IoError(InFile(path, std::string("cannot write: ") + std::strerror(err)));
  return Status::Ok();
}

}  // namespace

Status WriteFile(const std::string& path, std::string_view contents) {
  // A device, a FIFO or a symbolic link is written as it is; anything else
  // through a temporary file in the same folder, renamed over the old one,
  // so that a failure or a kill leaves the old file or the whole new one.
  struct stat old;
  const bool exists = ::lstat(path.c_str(), &old) == 0;
  if (exists && !S_ISREG(old.st_mode)) return WriteTo(path, path, contents);
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  Status written = WriteTo(temp, path, contents);
  if (written.ok() && exists) (void)::chmod(temp.c_str(), old.st_mode & 07777);
  if (written.ok() && std::rename(temp.c_str(), path.c_str()) != 0)
    written = IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno)));
  if (!written.ok()) std::remove(temp.c_str());
  return written;
}

}  // namespace els
