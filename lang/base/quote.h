// Quote(text): a word as it is shown in messages, in double quotes, with
// control characters, quotes and backslashes escaped so that what a user
// typed by mistake (a stray ^D, a tab) is visible.
#pragma once

#include <string>
#include <string_view>

namespace els {

std::string Quote(std::string_view text);

}  // namespace els
