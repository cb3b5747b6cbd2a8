#include "lang/base/quote.h"

#include <cstdio>

namespace els {

std::string Quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;  // printable ASCII and UTF-8 bytes as they are
    }
  }
  return out + "\"";
}

}  // namespace els
