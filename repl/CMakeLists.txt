add_subdirectory(eval)
add_library(els_repl STATIC
  args.cc ask_commands.cc dataset_commands.cc eval_commands.cc grnn_commands.cc ground_commands.cc history_file.cc lang_commands.cc line_editor.cc map_commands.cc render_commands.cc robot_commands.cc scene_commands.cc session.cc session_commands.cc where_commands.cc)
els_includes(els_repl repl)
target_link_libraries(els_repl
  PUBLIC els_eval els_control els_vision els_world els_lang
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::LIBEDIT)

add_executable(els main.cc)
# OpenCV and OSMesa come in libels_media.so, loaded on first use.
target_link_libraries(els PRIVATE els_repl els_media_loader els_grnn_loader)
add_dependencies(els els_grnn)
target_compile_definitions(els PRIVATE ELS_VERSION="${PROJECT_VERSION}")
set_target_properties(els PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
