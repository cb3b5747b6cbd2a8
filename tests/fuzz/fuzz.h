// Shared by the fuzz targets: the input as text, and a trap that libFuzzer
// reports as a crash when a property fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace els::fuzz {

inline std::string_view Text(const uint8_t* data, size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

inline void Require(bool property) {
  if (!property) __builtin_trap();
}

}  // namespace els::fuzz
