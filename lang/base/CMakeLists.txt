add_library(els_base STATIC file.cc format.cc json_text.cc lines.cc number.cc quote.cc suggest.cc)
els_includes(els_base lang/base)
target_link_libraries(els_base PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
