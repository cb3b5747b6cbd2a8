// An utterance of several instructions, one after another: "put the red
// cube in the bowl, then put the blue cube left of it", "pick up the
// cylinder. put it behind the bowl." A new step starts at an instruction
// verb that follows ",", ";", ".", "and" or "then" (any run of them).
// Thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace els {

/// The steps of `text`, in order; each is `text` with every character
/// outside the step (and the words between steps) blanked to one space, so a
/// step's error columns are the utterance's. Text that does not start with
/// an instruction verb is one step, unchanged.
std::vector<std::string> SplitSteps(std::string_view text);

}  // namespace els
