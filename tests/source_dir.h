// ELS_SOURCE_DIR for the tests and benchmarks: the source tree, found at run
// time three folders up from the binary (TREE/BUILD/tests/NAME), so that no
// compiled object depends on where the tree is (ccache shares them between
// clones). CMake force-includes this header into every test source.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace els::test {

inline const char* SourceDir() {
  static const std::string dir = [] {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    return error ? std::string(".") : exe.parent_path().parent_path().parent_path().string();
  }();
  return dir.c_str();
}

}  // namespace els::test
