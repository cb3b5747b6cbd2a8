add_library(els_vision STATIC camera.cc image_io.cc renderer.cc snapshot.cc)
target_link_libraries(els_vision
  PUBLIC els_world els_lang Eigen3::Eigen
  PRIVATE els_opencv PkgConfig::OSMESA nlohmann_json::nlohmann_json)
