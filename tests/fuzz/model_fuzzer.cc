// The readers of the four model files (where, size, what, what generator):
// no crash, leak or hang on any input.
#include "tests/fuzz/fuzz.h"
#include "vision/what_generator.h"
#include "vision/what_model.h"
#include "world/size_model.h"
#include "world/where_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = els::fuzz::Text(data, size);
  (void)els::WhereModel::FromJson(text, "where.json");
  (void)els::SizeModel::FromJson(text, "size.json");
  (void)els::WhatModel::FromJson(text, "what.json");
  (void)els::WhatGenerator::FromJson(text, "what_generator.json");
  return 0;
}
