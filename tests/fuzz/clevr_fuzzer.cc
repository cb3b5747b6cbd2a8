// The CLEVR scenes reader: no crash, leak or hang; a scene it imports is a
// valid els scene.
#include "tests/fuzz/fuzz.h"
#include "world/clevr.h"
#include "world/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = els::fuzz::Text(data, size);
  for (int index : {0, 1}) {
    els::StatusOr<els::Scene> scene = els::ClevrSceneFromJson(text, "f.json", index);
    if (scene.ok()) els::fuzz::Require(els::SceneFromJson(els::SceneToJson(*scene), "back.json").ok());
  }
  return 0;
}
