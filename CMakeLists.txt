cmake_minimum_required(VERSION 3.25)
project(els VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Our static libraries are also linked into the module libels_media.so.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Fixed-size Eigen is much faster at -O3; no -march=native (breaks callgrind).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(ELS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ELS_TESTS "Build unit tests" ON)
option(ELS_BENCH "Build benchmarks" ON)
option(ELS_FUZZ "Build the parser fuzzer (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(ELS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()
if(ELS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Third-party dependencies, all from Debian (scripts/packages.txt).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Bullet REQUIRED)
find_package(NLopt REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(els_opencv INTERFACE)
target_include_directories(els_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
foreach(component core imgproc imgcodecs videoio)
  find_library(OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  target_link_libraries(els_opencv INTERFACE ${OPENCV_${component}_LIBRARY})
endforeach()

add_library(els_bullet INTERFACE)
target_include_directories(els_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(els_bullet INTERFACE ${BULLET_LIBRARIES})

# One static library per folder, linked only along
# lang/base -> lang -> world -> vision -> control -> repl/eval -> repl.
# Each library sees only its own folder's headers and those of the libraries
# it links: its include root (build/include/TARGET) holds a link to its folder
# alone, so a wrong include fails to compile.
function(els_includes target folder)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

add_subdirectory(lang)
add_subdirectory(world)
add_subdirectory(vision)
add_subdirectory(control)
add_subdirectory(repl)

if(ELS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
