// Whole-word number parsing: the text is one number or it is not.
#pragma once

#include <optional>
#include <string_view>

namespace els {

/// A whole decimal integer, or nullopt.
std::optional<long long> ParseInt(std::string_view text);
/// A whole finite decimal number, or nullopt.
std::optional<double> ParseNumber(std::string_view text);

}  // namespace els
