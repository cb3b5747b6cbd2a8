add_subdirectory(base)
add_library(els_lang STATIC dependency_tree.cc lexicon.cc noun_phrase.cc parser.cc tree_text.cc conllu.cc question.cc
            steps.cc)
els_includes(els_lang lang)
target_link_libraries(els_lang PUBLIC els_base)
