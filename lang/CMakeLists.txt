add_library(els_lang STATIC file.cc quote.cc suggest.cc)
target_include_directories(els_lang PUBLIC ${PROJECT_SOURCE_DIR})
