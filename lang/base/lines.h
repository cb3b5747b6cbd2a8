// SplitLines(text): the lines of a text file, for readers that name "FILE:LINE".
#pragma once

#include <string_view>
#include <vector>

namespace els {

/// The lines of `text`, line k + 1 at index k, without their "\n" (or "\r\n");
/// a final newline ends the last line rather than starting an empty one.
std::vector<std::string_view> SplitLines(std::string_view text);

}  // namespace els
