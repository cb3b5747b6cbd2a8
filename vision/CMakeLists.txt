# Cameras and framing: no third-party library beyond Eigen.
add_library(els_vision STATIC answering.cc assignment.cc camera.cc compare.cc dataset.cc detection_eval.cc feature_map.cc flat_space.cc ground_lifting.cc grounding.cc image_header.cc learned_map.cc
  lifting/camouflage.cc lifting/cuts.cc lifting/ground.cc lifting/joins.cc lifting/lifter.cc lifting/regions.cc
  lifting/shape_fit.cc lifting/surface.cc
  module_loader.cc render_style.cc refexps.cc proposals.cc snapshot.cc what_generator.cc what_model.cc)
els_includes(els_vision vision)
target_link_libraries(els_vision
  PUBLIC els_world els_lang Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# Everything that touches OpenCV or OSMesa (see media.h), compiled once and
# used two ways: linked directly (els_media_static: tests, benchmarks) or as
# the module libels_media.so that els loads on first use (els_media_loader).
add_library(els_media_objects OBJECT contact_sheet.cc image_io.cc renderer.cc video.cc)
target_link_libraries(els_media_objects PUBLIC els_vision PRIVATE els_opencv PkgConfig::OSMESA)
set_target_properties(els_media_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(els_media_static STATIC $<TARGET_OBJECTS:els_media_objects>)
target_link_libraries(els_media_static PUBLIC els_vision PRIVATE els_opencv PkgConfig::OSMESA)

add_library(els_media MODULE media_module.cc $<TARGET_OBJECTS:els_media_objects>)
target_link_libraries(els_media PRIVATE els_vision els_opencv PkgConfig::OSMESA)
set_target_properties(els_media PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Only els_media_api is exported; the module binds to its own copies of ours.
target_link_options(els_media PRIVATE -Wl,-Bsymbolic -Wl,--exclude-libs,ALL -Wl,--no-undefined)

add_library(els_media_loader STATIC media_loader.cc)
target_link_libraries(els_media_loader PUBLIC els_vision)
add_dependencies(els_media_loader els_media)

# The GRNN (libtorch; see grnn_api.h), built as the media code is: linked
# directly (els_grnn_static: tests) or as the module libels_grnn.so that els
# loads on first use (els_grnn_loader).
find_package(Torch REQUIRED)
# Training across processes uses c10d's Gloo group, in libtorch_cpu; its
# headers need Gloo's (libgloo-dev).
find_library(GLOO_LIBRARY gloo REQUIRED)
list(APPEND TORCH_LIBRARIES ${GLOO_LIBRARY})
add_library(els_grnn_objects OBJECT grnn.cc)
target_link_libraries(els_grnn_objects PUBLIC els_vision PRIVATE ${TORCH_LIBRARIES})
target_compile_definitions(els_grnn_objects PRIVATE USE_C10D_GLOO)
set_target_properties(els_grnn_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_library(els_grnn_static STATIC $<TARGET_OBJECTS:els_grnn_objects>)
target_link_libraries(els_grnn_static PUBLIC els_vision PRIVATE ${TORCH_LIBRARIES})
add_library(els_grnn MODULE grnn_module.cc $<TARGET_OBJECTS:els_grnn_objects>)
target_link_libraries(els_grnn PRIVATE els_vision ${TORCH_LIBRARIES})
set_target_properties(els_grnn PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(els_grnn PRIVATE -Wl,-Bsymbolic -Wl,--exclude-libs,ALL -Wl,--no-undefined)
# The module is built with els (repl/CMakeLists.txt), not with everything
# that links the loader: libtorch 1.13's headers do not compile with clang 14
# (the fuzzers' compiler), and the fuzzers need no module.
add_library(els_grnn_loader STATIC grnn_loader.cc)
target_link_libraries(els_grnn_loader PUBLIC els_vision)
