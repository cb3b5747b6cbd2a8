// EvalHooks: how a long evaluation reports progress and learns it should stop.
#pragma once

#include <functional>
#include <string_view>

#include "lang/base/status.h"
#include "vision/camera.h"
#include "vision/feature_map.h"
#include "vision/image.h"

namespace els {

/// Each may be empty.
struct EvalHooks {
  std::function<void(std::string_view label, int done, int total)> progress;
  std::function<bool()> interrupted;  // polled between views and items
  /// When set, lifts each view into the (cleared) map in place of the rules
  /// or its depth: the learned lifting. Depth is empty for colour alone.
  std::function<Status(const ImageRgb8&, const ImageDepth&, const Camera&, FeatureMap&)> lift;
  bool Interrupted() const { return interrupted && interrupted(); }
};

}  // namespace els
