add_library(els_lang STATIC dependency_tree.cc file.cc lexicon.cc parser.cc quote.cc suggest.cc tree_text.cc conllu.cc)
target_include_directories(els_lang PUBLIC ${PROJECT_SOURCE_DIR})
