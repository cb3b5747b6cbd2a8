// Image<T>: a row-major pixel buffer with interleaved channels.
//
// Our headers speak this type; cv::Mat stays inside the .cc files that read
// and write files. A plain value type.
#pragma once

#include <cstdint>
#include <vector>

namespace els {

template <typename T>
struct Image {
  int width = 0, height = 0, channels = 1;
  std::vector<T> pixels;  // size width * height * channels

  Image() = default;
  Image(int w, int h, int c, T fill = T()) : width(w), height(h), channels(c),
      pixels(static_cast<size_t>(w) * h * c, fill) {}

  T& at(int x, int y, int c = 0) { return pixels[(static_cast<size_t>(y) * width + x) * channels + c]; }
  const T& at(int x, int y, int c = 0) const {
    return pixels[(static_cast<size_t>(y) * width + x) * channels + c];
  }
  bool empty() const { return pixels.empty(); }
};

using ImageRgb8 = Image<uint8_t>;   // 3 channels, sRGB
using ImageDepth = Image<float>;    // metres along the optical axis, 0 = none
using ImageMask = Image<uint8_t>;   // 0 = background, k = object k (1-based)

}  // namespace els
