// A path in a temporary directory of this test process's own (its name
// carries the process id, and it is removed when the process exits), so that
// two test runs on one machine (a build and its sanitizer build, say) do not
// write over each other's files.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace els {

inline std::filesystem::path TempPath(const std::string& name) {
  struct Dir {
    std::filesystem::path path = std::filesystem::temp_directory_path() / ("els_tests." + std::to_string(::getpid()));
    Dir() { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Dir dir;
  return dir.path / name;
}

}  // namespace els
