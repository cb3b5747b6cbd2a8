// Whole-file reading and writing with errors that name the file.
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"

namespace els {

/// The most bytes ReadFile reads: past it a file is refused. Room for the
/// largest file els reads, a 4096 x 4096 RGB PNG (48 MiB before compression).
inline constexpr size_t kMaxFileBytes = size_t{256} << 20;

/// The bytes of `path`, or an error naming it: NotFound, IoError with the OS
/// reason, InvalidArgument for a folder, a device or more than `max_bytes`,
/// Interrupted when a signal cuts a blocking read (a FIFO) short.
StatusOr<std::string> ReadFile(const std::string& path, size_t max_bytes = kMaxFileBytes);

/// Replaces `path` with `contents`, through a temporary file in its folder and
/// a rename (the old file or the whole new one, never a part); a device, FIFO
/// or symbolic link is written in place. IoError names the path and the reason.
Status WriteFile(const std::string& path, std::string_view contents);

/// Appends `contents` to `path` under an exclusive lock (flock), for a file
/// several processes add to; a new or empty file gets `header` first. A file
/// that ReplaceFileIf renamed into place while this waited is appended to
/// as it is now.
Status AppendFile(const std::string& path, std::string_view contents, std::string_view header = "");

/// Under the same lock: when `path` still holds `expected`, replaces it with
/// `contents` as WriteFile does; otherwise leaves it (another process wrote
/// since). OK either way unless the write fails.
Status ReplaceFileIf(const std::string& path, std::string_view expected, std::string_view contents);

/// OK when WriteFile(path, ...) may write there: `path` is not a folder and
/// its folder exists and is writable. For commands that write several files,
/// to refuse before writing any.
Status CheckWritable(const std::string& path);

/// `message` prefixed with "PATH: ", the convention for errors about a file.
std::string InFile(const std::string& path, std::string_view message);

}  // namespace els
