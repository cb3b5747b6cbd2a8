// ELS_DEMAND(condition, values...): an always-on invariant check.
//
// For our own bugs only: caller mistakes are a Status. On failure it prints
// the condition, the location and the values named, then aborts.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace els::internal {

template <typename... Values>
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const char* names, const Values&... values) {
  std::ostringstream out;
  ((out << ' ' << values), ...);
  std::fprintf(stderr, "%s:%d: invariant failed: %s [%s =%s]\n", file, line, condition,
               names, out.str().c_str());
  std::abort();
}

}  // namespace els::internal

#define ELS_DEMAND(condition, ...)                                                  \
  do {                                                                              \
    if (!(condition))                                                               \
      ::els::internal::DemandFailed(#condition, __FILE__, __LINE__, #__VA_ARGS__,   \
                                    __VA_ARGS__);                                   \
  } while (0)
