// Reading and writing images as PNG files, and depth also as OpenEXR
// (through OpenCV).
//
// Colour is 8-bit RGB; PNG depth is 16-bit, value = metres * depth_scale, 0 =
// no depth (values past 65535 are clipped to 0 rather than wrapped); EXR
// depth is one 32-bit float channel in metres, 0 = no depth; masks are 8-bit
// with 0 = background. Errors name the file and what is wrong. OpenCV reads
// and writes EXR only when OPENCV_IO_ENABLE_OPENEXR is set: these functions
// set it (setenv, so not concurrently with other threads' getenv).
#pragma once

#include <string>

#include "lang/base/status.h"
#include "vision/image.h"
#include "vision/image_header.h"

namespace els {

inline constexpr double kDepthScale = 1000;  // millimetres

Status WriteRgbPng(const ImageRgb8& image, const std::string& path);
Status WriteDepthPng(const ImageDepth& depth_m, const std::string& path, double depth_scale = kDepthScale);
Status WriteMaskPng(const ImageMask& mask, const std::string& path);
Status WriteDepthExr(const ImageDepth& depth_m, const std::string& path);

/// The readers check the header before decoding (see image_header.h): at
/// most kMaxImagePixels, and `expected` when it is known, which the camera
/// file `expected_from` says.
StatusOr<ImageRgb8> ReadRgbPng(const std::string& path, ImageExtent expected = {},
                               const std::string& expected_from = "");
/// A 16-bit single-channel PNG, divided by `depth_scale`; or, for a name
/// ending in .exr, a 32-bit float single-channel EXR in metres.
StatusOr<ImageDepth> ReadDepth(const std::string& path, double depth_scale = kDepthScale, ImageExtent expected = {},
                               const std::string& expected_from = "");
StatusOr<ImageMask> ReadMaskPng(const std::string& path, ImageExtent expected = {},
                                const std::string& expected_from = "");

/// PNG bytes of `image`, for callers that write elsewhere (and benchmarks).
StatusOr<std::string> EncodeRgbPng(const ImageRgb8& image);

}  // namespace els
