// The els scene reader: no crash, leak or hang; a scene it accepts is one
// SaveScene can write and that reads back the same.
#include "tests/fuzz/fuzz.h"
#include "world/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  els::StatusOr<els::Scene> scene = els::SceneFromJson(els::fuzz::Text(data, size), "f.json");
  if (scene.ok()) {
    const std::string text = els::SceneToJson(*scene);
    els::StatusOr<els::Scene> back = els::SceneFromJson(text, "back.json");
    els::fuzz::Require(back.ok() && els::SceneToJson(*back) == text);
  }
  return 0;
}
