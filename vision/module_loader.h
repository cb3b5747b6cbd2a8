// Opening a shared module that lives beside the running executable (the
// media and GRNN modules: vision/media.h, vision/grnn_api.h).
#pragma once

#include <string>
#include <string_view>

#include "lang/base/status.h"

namespace els {

/// The address of `symbol` in FILE of the executable's folder, opened once
/// and never closed; `what` names the module in errors.
StatusOr<void*> OpenBesideExecutable(const std::string& file, const char* symbol, std::string_view what);

}  // namespace els
