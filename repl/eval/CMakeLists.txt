# The evaluation harnesses, and all knowledge of dataset file names: results
# as values, printed by the shell's eval commands.
add_library(els_eval STATIC afford_eval.cc afford_sets.cc clevr_eval.cc grounding_eval.cc question_eval.cc proposal_eval.cc table3.cc view_fusion.cc)
els_includes(els_eval repl/eval)
target_link_libraries(els_eval
  PUBLIC els_control els_vision els_world els_lang
  PRIVATE nlohmann_json::nlohmann_json)
