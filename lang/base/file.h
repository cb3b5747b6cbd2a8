// Whole-file reading and writing with errors that name the file.
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"

namespace els {

/// The bytes of `path`, or NotFound / IoError naming it and the OS reason.
StatusOr<std::string> ReadFile(const std::string& path);

/// Replaces `path` with `contents`, through a temporary file in its folder and
/// a rename (the old file or the whole new one, never a part); a device, FIFO
/// or symbolic link is written in place. IoError names the path and the reason.
Status WriteFile(const std::string& path, std::string_view contents);

/// `message` prefixed with "PATH: ", the convention for errors about a file.
std::string InFile(const std::string& path, std::string_view message);

}  // namespace els
