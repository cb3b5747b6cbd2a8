// The width and height an image file declares in its header (PNG, JPEG,
// OpenEXR), read without decoding: a 1 MB PNG may claim 20000x20000 pixels,
// and decoding it would take gigabytes before any size check.
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"

namespace els {

struct ImageExtent {
  int width = 0, height = 0;  // 0 x 0: not known
  bool known() const { return width > 0; }
  bool operator==(const ImageExtent&) const = default;
};

/// The most pixels an image file may have (4096 x 4096, the largest render).
inline constexpr long long kMaxImagePixels = 4096LL * 4096;

/// The extent `bytes` (a whole file, or at least its header) declares.
/// Corrupt, naming `path`, when they are empty, not PNG, JPEG or EXR, or cut
/// short; InvalidArgument past kMaxImagePixels or, when `expected` is known,
/// when the extent differs from it (`expected_from` names what said so).
StatusOr<ImageExtent> CheckImageHeader(std::string_view bytes, const std::string& path, ImageExtent expected = {},
                                       std::string_view expected_from = "");

}  // namespace els
