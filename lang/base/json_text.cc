#include "lang/base/json_text.h"

#include <algorithm>
#include <cmath>

namespace els {
namespace {

bool Flat(const nlohmann::json& j) {
  return !j.is_structured() || j.empty() ||
         (j.is_array() && std::none_of(j.begin(), j.end(), [](const nlohmann::json& e) { return e.is_structured(); }));
}

void Write(const nlohmann::json& j, int depth, std::string& out) {
  if (Flat(j)) {
    out += DumpJson(j);
    return;
  }
  const std::string indent(2 * (depth + 1), ' ');
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  size_t i = 0;
  for (auto it = j.begin(); it != j.end(); ++it, ++i) {
    out += indent;
    if (object) out += DumpJson(it.key()) + ": ";
    Write(*it, depth + 1, out);
    out += i + 1 < j.size() ? ",\n" : "\n";
  }
  out += std::string(2 * depth, ' ') + (object ? "}" : "]");
}

}  // namespace

std::string DumpJson(const nlohmann::json& doc, int indent) {
  return doc.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string NonFinitePath(const nlohmann::json& doc) {
  if (doc.is_number_float() && !std::isfinite(doc.get<double>())) return "(the document)";
  for (auto it = doc.begin(); doc.is_structured() && it != doc.end(); ++it) {
    const std::string key = doc.is_object() ? it.key() : "[" + std::to_string(it - doc.begin()) + "]";
    if (it->is_number_float() && !std::isfinite(it->get<double>())) return key;
    const std::string inner = NonFinitePath(*it);
    if (!inner.empty()) return key + (inner[0] == '[' ? "" : ".") + inner;
  }
  return "";
}

std::string JsonText(const nlohmann::json& doc) {
  std::string out;
  Write(doc, 0, out);
  out += "\n";
  return out;
}

}  // namespace els
