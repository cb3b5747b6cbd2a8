// Reading and writing images as PNG files (through OpenCV).
//
// Colour is 8-bit RGB; depth is 16-bit, value = metres * depth_scale, 0 =
// no depth (values past 65535 are clipped to 0 rather than wrapped); masks
// are 8-bit with 0 = background. Errors name the file and what is wrong.
#pragma once

#include <string>

#include "lang/status.h"
#include "vision/image.h"

namespace els {

inline constexpr double kDepthScale = 1000;  // millimetres

Status WriteRgbPng(const ImageRgb8& image, const std::string& path);
Status WriteDepthPng(const ImageDepth& depth_m, const std::string& path, double depth_scale = kDepthScale);
Status WriteMaskPng(const ImageMask& mask, const std::string& path);

StatusOr<ImageRgb8> ReadRgbPng(const std::string& path);
/// A 16-bit single-channel PNG, divided by `depth_scale`.
StatusOr<ImageDepth> ReadDepthPng(const std::string& path, double depth_scale = kDepthScale);
StatusOr<ImageMask> ReadMaskPng(const std::string& path);

/// PNG bytes of `image`, for callers that write elsewhere (and benchmarks).
StatusOr<std::string> EncodeRgbPng(const ImageRgb8& image);

}  // namespace els
