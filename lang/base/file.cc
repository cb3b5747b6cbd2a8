#include "lang/base/file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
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
  if (::fstat(fd, &info) != 0) {
    const int err = errno;
    ::close(fd);
    return IoError(InFile(path, std::string("cannot read: ") + std::strerror(err)));
  }
  if (S_ISDIR(info.st_mode) || S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)) {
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

Status CannotWrite(const std::string& path, int err) {
  return IoError(InFile(path, std::string("cannot write: ") + std::strerror(err)));
}

// Writes `contents` to the open `fd` (and to disk, when `sync`); errors name
// `path` with errno of the call that failed. Closes `fd` on failure only.
Status WriteAll(int fd, const std::string& path, std::string_view contents, bool sync) {
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      return CannotWrite(path, err);
    }
    done += static_cast<size_t>(n);
  }
  if (sync && ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return CannotWrite(path, err);
  }
  return Status::Ok();
}

// An open descriptor holding an exclusive lock on its file, closed (and so
// unlocked) when it goes.
class LockedFile {
 public:
  LockedFile(const std::string& path, int flags) : fd_(::open(path.c_str(), flags | O_CLOEXEC, 0600)) {
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~LockedFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  LockedFile(const LockedFile&) = delete;
  LockedFile& operator=(const LockedFile&) = delete;
  int fd() const { return fd_; }
  /// The descriptor, which WriteAll closes if it fails.
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

std::string FolderOf(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Status AppendFile(const std::string& path, std::string_view contents, std::string_view header) {
  for (int attempt = 0;; ++attempt) {
    LockedFile file(path, O_WRONLY | O_APPEND | O_CREAT);
    if (file.fd() < 0) return CannotWrite(path, errno);
    // Renamed over while this waited for the lock: append to the new file.
    struct stat held, named;
    if (::fstat(file.fd(), &held) != 0) return CannotWrite(path, errno);
    if (attempt < 3 && (::stat(path.c_str(), &named) != 0 || named.st_ino != held.st_ino)) continue;
    std::string bytes = held.st_size == 0 ? std::string(header) : std::string();
    bytes.append(contents);
    const int fd = file.release();
    ELS_RETURN_IF_ERROR(WriteAll(fd, path, bytes, /*sync=*/false));
    return ::close(fd) == 0 ? Status::Ok() : CannotWrite(path, errno);
  }
}

Status ReplaceFileIf(const std::string& path, std::string_view expected, std::string_view contents) {
  LockedFile lock(path, O_RDONLY);
  if (lock.fd() < 0) return CannotWrite(path, errno);
  StatusOr<std::string> now = ReadFile(path);
  if (!now.ok() || *now != expected) return Status::Ok();
  return WriteFile(path, contents);
}

Status CheckWritable(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    return InvalidArgument(InFile(path, "is a folder; nothing was written"));
  if (::access(FolderOf(path).c_str(), W_OK) != 0)
    return IoError(InFile(path, std::string("cannot write: ") + std::strerror(errno) + "; nothing was written"));
  return Status::Ok();
}

Status WriteFile(const std::string& path, std::string_view contents) {
  // A device, a FIFO or a symbolic link is written as it is. Anything else
  // goes to an unnamed file in the same folder (O_TMPFILE; where the file
  // system has none, a named one), on disk before it gets a name: `path`
  // itself when there is no old file, else a temporary name renamed over
  // the old file at once. A failure, a kill or a power cut leaves the old
  // file or the whole new one, and a kill leaves nothing beside it but in
  // the two system calls between naming and renaming.
  struct stat old;
  const bool exists = ::lstat(path.c_str(), &old) == 0;
  if (exists && !S_ISREG(old.st_mode)) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) return CannotWrite(path, errno);
    ELS_RETURN_IF_ERROR(WriteAll(fd, path, contents, /*sync=*/false));
    return ::close(fd) == 0 ? Status::Ok() : CannotWrite(path, errno);
  }
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  int fd = ::open(FolderOf(path).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  const bool unnamed = fd >= 0;
  if (!unnamed) fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return CannotWrite(path, errno);
  if (exists) (void)::fchmod(fd, old.st_mode & 07777);
  Status written = WriteAll(fd, path, contents, /*sync=*/true);
  if (!written.ok()) {
    if (!unnamed) ::unlink(temp.c_str());
    return written;
  }
  if (unnamed) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    if (!exists && ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0)
      return ::close(fd) == 0 ? Status::Ok() : CannotWrite(path, errno);
    ::unlink(temp.c_str());  // a stale one of an earlier process with this pid
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) != 0 ||
        std::rename(temp.c_str(), path.c_str()) != 0) {
      const int err = errno;
      ::unlink(temp.c_str());
      ::close(fd);
      return CannotWrite(path, err);
    }
    return ::close(fd) == 0 ? Status::Ok() : CannotWrite(path, errno);
  }
  if (::close(fd) != 0) written = CannotWrite(path, errno);
  if (written.ok() && std::rename(temp.c_str(), path.c_str()) != 0) written = CannotWrite(path, errno);
  if (!written.ok()) ::unlink(temp.c_str());
  return written;
}

}  // namespace els
