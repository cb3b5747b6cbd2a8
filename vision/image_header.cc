#include "vision/image_header.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>

#include "lang/base/file.h"
#include "lang/base/format.h"

namespace els {
namespace {

uint32_t BigEndian32(const unsigned char* p) {
  return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
}
uint32_t LittleEndian32(const unsigned char* p) {
  return uint32_t{p[3]} << 24 | uint32_t{p[2]} << 16 | uint32_t{p[1]} << 8 | p[0];
}

// PNG: the signature, then the IHDR chunk: length, "IHDR", width, height.
bool PngExtent(std::string_view b, ImageExtent& extent, bool& truncated) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (b.substr(0, 8) != std::string_view(kSignature, 8)) return false;
  truncated = b.size() < 24 || b.substr(12, 4) != "IHDR";
  if (truncated) return true;
  const auto* p = reinterpret_cast<const unsigned char*>(b.data());
  extent = {static_cast<int>(std::min<uint32_t>(BigEndian32(p + 16), INT32_MAX)),
            static_cast<int>(std::min<uint32_t>(BigEndian32(p + 20), INT32_MAX))};
  return true;
}

// JPEG: segments after the SOI marker up to a start-of-frame (SOF0..SOF15
// but DHT, JPG and DAC), whose payload holds precision, height, width.
bool JpegExtent(std::string_view b, ImageExtent& extent, bool& truncated) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data());
  if (b.size() < 3 || p[0] != 0xFF || p[1] != 0xD8 || p[2] != 0xFF) return false;
  truncated = true;
  size_t i = 2;
  while (i + 4 <= b.size()) {
    if (p[i] != 0xFF) return true;  // not a marker: corrupt
    const unsigned char marker = p[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    const size_t length = size_t{p[i + 2]} << 8 | p[i + 3];
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) {
      if (i + 9 > b.size()) return true;
      extent = {int{p[i + 7]} << 8 | p[i + 8], int{p[i + 5]} << 8 | p[i + 6]};
      truncated = false;
      return true;
    }
    if (length < 2) return true;
    i += 2 + length;
  }
  return true;
}

// OpenEXR: magic, version, then attributes (name\0 type\0 size value) up to
// an empty name; "dataWindow" is a box2i of xMin, yMin, xMax, yMax. Every
// attribute must fit in the bytes there are: OpenEXR allocates what one
// declares before it reads it.
bool ExrExtent(std::string_view b, ImageExtent& extent, bool& truncated) {
  if (b.substr(0, 4) != std::string_view("\x76\x2f\x31\x01", 4)) return false;
  truncated = true;
  const auto* p = reinterpret_cast<const unsigned char*>(b.data());
  ImageExtent found;
  size_t i = 8;
  while (i < b.size()) {
    const size_t name_end = b.find('\0', i);
    if (name_end == std::string_view::npos) return true;
    if (name_end == i) {  // the end of the header
      extent = found;
      truncated = !found.known();
      return true;
    }
    const size_t type_end = b.find('\0', name_end + 1);
    if (type_end == std::string_view::npos || type_end + 5 > b.size()) return true;
    const uint32_t size = LittleEndian32(p + type_end + 1);
    const size_t value = type_end + 5;
    if (size > b.size() - value) return true;
    if (b.substr(i, name_end - i) == "dataWindow" && size == 16) {
      const auto corner = [&](size_t k) { return static_cast<int32_t>(LittleEndian32(p + value + 4 * k)); };
      const long long w = static_cast<long long>(corner(2)) - corner(0) + 1;
      const long long h = static_cast<long long>(corner(3)) - corner(1) + 1;
      found = {static_cast<int>(std::clamp(w, 0LL, static_cast<long long>(INT32_MAX))),
               static_cast<int>(std::clamp(h, 0LL, static_cast<long long>(INT32_MAX)))};
    }
    i = value + size;
  }
  return true;
}

}  // namespace

StatusOr<ImageExtent> CheckImageHeader(std::string_view bytes, const std::string& path, ImageExtent expected,
                                       std::string_view expected_from) {
  if (bytes.empty()) return Corrupt(InFile(path, "empty file (0 bytes), not an image"));
  ImageExtent extent;
  bool truncated = false;
  const char* kind = PngExtent(bytes, extent, truncated)    ? "PNG"
                     : JpegExtent(bytes, extent, truncated) ? "JPEG"
                     : ExrExtent(bytes, extent, truncated)  ? "EXR"
                                                            : nullptr;
  if (kind == nullptr) return Corrupt(InFile(path, "not a PNG, JPEG or EXR image"));
  if (truncated || !extent.known() || extent.height <= 0)
    return Corrupt(InFile(path, Format("a corrupt %s image: no readable size in its header", kind)));
  if (static_cast<long long>(extent.width) * extent.height > kMaxImagePixels)
    return InvalidArgument(InFile(path, Format("%dx%d pixels; at most %lld (4096x4096) are read", extent.width,
                                               extent.height, kMaxImagePixels)));
  if (expected.known() && extent != expected)
    return InvalidArgument(InFile(path, Format("%dx%d, but %.*s is for %dx%d images", extent.width, extent.height,
                                               static_cast<int>(expected_from.size()), expected_from.data(),
                                               expected.width, expected.height)));
  return extent;
}

}  // namespace els
