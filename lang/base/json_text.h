// JsonText(doc): a JSON document as reviewable text. Objects are indented two
// spaces a level, one member a line; an array of scalars stays on one line
// (a tensor's row), an array of arrays puts each on its own line. Numbers
// are written as nlohmann's dump() writes them, so doubles round-trip exactly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace els {

std::string JsonText(const nlohmann::json& doc);

/// doc.dump(indent), with each byte of a string that is not UTF-8 written as
/// U+FFFD (a path or a typed word may hold any byte; JSON holds text).
std::string DumpJson(const nlohmann::json& doc, int indent = -1);

/// The path ("objects[2].center[0]") of the first number in `doc` that is
/// not finite, which dump() would write as null; "" when all are.
std::string NonFinitePath(const nlohmann::json& doc);

}  // namespace els
