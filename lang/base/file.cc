#include "lang/base/file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/base/format.h"

namespace els {

std::string InFile(const std::string& path, std::string_view message) {
  std::string text = path;
  text.append(": ").append(message);
  return text;
}

StatusOr<std::string> ReadFile(const std::string& path, size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == EINTR) return Interrupted();
    const std::string reason = InFile(path, std::string("cannot open: ") + std::strerror(err));
    return err == ENOENT ? NotFound(reason) : IoError(reason);
  }
  struct stat info;
  if (::fstat(fd, &info) != 0 || S_ISDIR(info.st_mode) || S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) {
    const bool folder = S_ISDIR(info.st_mode);
    ::close(fd);
    return InvalidArgument(InFile(path, folder ? "is a folder, not a file" : "is a device, not a file"));
  }
  const auto too_large = [&] {
    ::close(fd);
    return InvalidArgument(InFile(path, Format("larger than %zu MiB, the most a file may be", max_bytes >> 20)));
  };
  if (S_ISREG(info.st_mode) && static_cast<unsigned long long>(info.st_size) > max_bytes) return too_large();
  std::string contents;
  if (S_ISREG(info.st_mode)) contents.reserve(static_cast<size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      if (err == EINTR) return Interrupted();  // Ctrl-C while a FIFO blocks
      return IoError(InFile(path, std::string("cannot read: ") + std::strerror(err)));
    }
    if (contents.size() + static_cast<size_t>(n) > max_bytes) return too_large();
    contents.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return contents;
}

namespace {

// Writes `contents` to `target` (and to disk, when `sync`); errors name
// `path`, the file the caller asked for, with errno of the call that failed.
Status WriteTo(const std::string& target, const std::string& path, std::string_view contents, bool sync) {
  const auto failed = [&](int err) { return IoError(InFile(path, std::string("cannot write: ") + std::strerror(err))); };
  const int fd = ::open(target.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return failed(errno);
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      return failed(err);
    }
    done += static_cast<size_t>(n);
  }
  if (sync && ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return failed(err);
  }
  if (::close(fd) != 0) return failed(errno);
  return Status::Ok();
}

}  // namespace

Status CheckWritable(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    return InvalidArgument(InFile(path, "is a folder; nothing was written"));
  const size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (::access(folder.c_str(), W_OK) != 0)
    return IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno) + "; nothing was written"));
  return Status::Ok();
}

Status WriteFile(const std::string& path, std::string_view contents) {
  // A device, a FIFO or a symbolic link is written as it is; anything else
  // through a temporary file in the same folder, on disk before it is
  // renamed over the old one, so that a failure, a kill or a power cut
  // leaves the old file or the whole new one.
  struct stat old;
  const bool exists = ::lstat(path.c_str(), &old) == 0;
  if (exists && !S_ISREG(old.st_mode)) return WriteTo(path, path, contents, /*sync=*/false);
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  Status written = WriteTo(temp, path, contents, /*sync=*/true);
  if (written.ok() && exists) (void)::chmod(temp.c_str(), old.st_mode & 07777);
  if (written.ok() && std::rename(temp.c_str(), path.c_str()) != 0)
    written = IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno)));
  if (!written.ok()) std::remove(temp.c_str());
  return written;
}

}  // namespace els
