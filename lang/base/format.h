// Format(fmt, ...): printf into a std::string, of any length.
#pragma once

#include <string>

namespace els {

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace els
