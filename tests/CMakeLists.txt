find_package(GTest REQUIRED)
include(GoogleTest)

# ELS_SOURCE_DIR, found at run time from the binary's path (tests/source_dir.h).
function(els_source_dir target)
  target_compile_definitions(${target} PRIVATE "ELS_SOURCE_DIR=els::test::SourceDir()")
  target_compile_options(${target} PRIVATE "SHELL:-include ${PROJECT_SOURCE_DIR}/tests/source_dir.h")
endfunction()

# One test binary per library, its sources mirroring the library's folder.
function(els_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  els_source_dir(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

els_test(lang_tests
  lang/base/file_test.cc lang/base/format_test.cc lang/base/json_reader_test.cc lang/base/json_text_test.cc lang/base/lines_test.cc lang/base/quote_test.cc lang/base/status_test.cc
  lang/base/suggest_test.cc
  lang/conllu_test.cc lang/parser_test.cc lang/question_test.cc lang/steps_test.cc lang/tree_text_test.cc)
target_link_libraries(lang_tests PRIVATE els_lang)

els_test(world_tests
  world/attributes_test.cc world/box_test.cc world/clevr_test.cc world/generator_test.cc
  world/intersection_test.cc world/physics_test.cc world/relations_test.cc world/scene_json_test.cc
  world/affordance_test.cc world/imagination_test.cc world/robot_test.cc world/size_model_test.cc
  world/where_model_test.cc world/arm_world_test.cc)
target_link_libraries(world_tests PRIVATE els_world)

els_test(vision_tests
  vision/answering_test.cc vision/assignment_test.cc vision/camera_test.cc vision/clevr_public_test.cc vision/compare_test.cc vision/dataset_test.cc vision/detection_eval_test.cc vision/feature_map_test.cc
  vision/ground_lifting_test.cc vision/learned_map_test.cc vision/lifting/camouflage_test.cc vision/lifting/cuts_test.cc vision/lifting/ground_test.cc
  vision/lifting/joins_test.cc vision/lifting/regions_test.cc vision/lifting/shape_fit_test.cc vision/lifting/surface_test.cc
  vision/proposals_test.cc
  vision/flat_space_test.cc vision/grounding_test.cc vision/refexps_test.cc vision/what_generator_test.cc vision/what_model_test.cc
  vision/image_header_test.cc vision/image_io_test.cc
  vision/renderer_test.cc
  vision/snapshot_test.cc vision/video_test.cc)
target_link_libraries(vision_tests PRIVATE els_media_static nlohmann_json::nlohmann_json)

els_test(grnn_tests vision/grnn_test.cc)
target_link_libraries(grnn_tests PRIVATE els_grnn_static "$<LINK_GROUP:RESCAN,els_vision,els_media_static>")

els_test(control_tests control/grasp_test.cc control/ik_test.cc control/ilqr_test.cc control/instruction_test.cc control/reach_test.cc
  control/learned_dynamics_test.cc control/table_perception_test.cc control/tool_control_test.cc control/kinematic_chain_test.cc control/placement_test.cc)
target_link_libraries(control_tests PRIVATE els_control "$<LINK_GROUP:RESCAN,els_vision,els_media_static>")

els_test(eval_tests repl/eval/afford_eval_test.cc repl/eval/afford_sets_test.cc repl/eval/clevr_eval_test.cc repl/eval/grounding_eval_test.cc
  repl/eval/proposal_eval_test.cc repl/eval/table3_test.cc)
target_link_libraries(eval_tests PRIVATE els_eval "$<LINK_GROUP:RESCAN,els_vision,els_media_static>")

els_test(repl_tests repl/args_test.cc repl/history_file_test.cc repl/session_test.cc)
target_link_libraries(repl_tests PRIVATE els_repl els_media_static els_grnn_static nlohmann_json::nlohmann_json)

# Transcript tests: .els scripts carrying their expected output as FileCheck
# lines, run by LLVM's lit.
find_program(LIT_PY lit.py PATHS /usr/lib/llvm-14/build/utils/lit NO_DEFAULT_PATH REQUIRED)
find_program(FILECHECK FileCheck PATHS /usr/lib/llvm-14/bin NO_DEFAULT_PATH REQUIRED)
find_program(SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME transcripts
  COMMAND ${SYSTEM_PYTHON} ${LIT_PY} -sv
    --param els=$<TARGET_FILE:els> --param filecheck=${FILECHECK} --param build=${CMAKE_BINARY_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/transcripts)
set_tests_properties(transcripts PROPERTIES LABELS transcript)

# The fuzzers, one per input format: clang's libFuzzer (configure with
# clang++ and ELS_FUZZ); their seed corpora are fuzz/corpus/NAME/.
if(ELS_FUZZ)
  function(els_fuzzer name)
    add_executable(${name}_fuzzer fuzz/${name}_fuzzer.cc)
    target_link_libraries(${name}_fuzzer PRIVATE ${ARGN})
    target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endfunction()
  els_fuzzer(parse els_lang)
  els_fuzzer(conllu els_lang)
  els_fuzzer(tree_text els_lang)
  els_fuzzer(scene els_world)
  els_fuzzer(clevr els_world)
  els_fuzzer(camera els_vision)
  els_fuzzer(model els_vision)
  els_fuzzer(image els_media_static)
  els_fuzzer(command els_repl els_grnn_loader "$<LINK_GROUP:RESCAN,els_vision,els_media_static>")
endif()

if(ELS_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(els_bench bench/els_bench.cc)
  target_link_libraries(els_bench PRIVATE els_repl els_media_static els_grnn_static benchmark::benchmark)
  target_include_directories(els_bench PRIVATE ${PROJECT_SOURCE_DIR})
  els_source_dir(els_bench)
endif()
