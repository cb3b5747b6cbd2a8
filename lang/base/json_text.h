// JsonText(doc): a JSON document as reviewable text. Objects are indented two
// spaces a level, one member a line; an array of scalars stays on one line
// (a tensor's row), an array of arrays puts each on its own line. Numbers
// are written as nlohmann's dump() writes them, so doubles round-trip exactly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace els {

std::string JsonText(const nlohmann::json& doc);

}  // namespace els
