// EvalHooks: how a long evaluation reports progress and learns it should stop.
#pragma once

#include <functional>
#include <string_view>

namespace els {

/// Both may be empty.
struct EvalHooks {
  std::function<void(std::string_view label, int done, int total)> progress;
  std::function<bool()> interrupted;  // polled between views and items
  bool Interrupted() const { return interrupted && interrupted(); }
};

}  // namespace els
