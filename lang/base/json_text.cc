#include "lang/base/json_text.h"

#include <algorithm>

namespace els {
namespace {

bool Flat(const nlohmann::json& j) {
  return !j.is_structured() || j.empty() ||
         (j.is_array() && std::none_of(j.begin(), j.end(), [](const nlohmann::json& e) { return e.is_structured(); }));
}

void Write(const nlohmann::json& j, int depth, std::string& out) {
  if (Flat(j)) {
    out += j.dump();
    return;
  }
  const std::string indent(2 * (depth + 1), ' ');
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += indent;
    if (object) out += nlohmann::json(it.key()).dump() + ": ";
    Write(*it, depth + 1, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += std::string(2 * depth, ' ') + (object ? "}" : "]");
}

}  // namespace

std::string JsonText(const nlohmann::json& doc) {
  std::string out;
  Write(doc, 0, out);
  out += "\n";
  return out;
}

}  // namespace els
