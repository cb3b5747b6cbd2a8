// Typed access to a parsed JSON document whose errors name the file and
// the JSON path ("s.json: objects[2].size: ..."). For the .cc files that read JSON.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "lang/base/status.h"
#include "lang/base/suggest.h"

namespace els::json_reader {

using Json = nlohmann::json;

namespace internal {

// "LINE:COLUMN" of the 1-based byte `byte` of `text`.
inline std::string LineColumn(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace internal

/// Parses `text`; a syntax error or a number past double's range names the
/// line and column. Throws nothing.
inline StatusOr<Json> Parse(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line
    // 3, column 15: syntax error while parsing value - unexpected '}'; ...".
    std::string what = e.what();
    const size_t dash = what.find(" - ");
    if (dash != std::string::npos) what = what.substr(dash + 3);
    return Corrupt(source + ":" + internal::LineColumn(text, e.byte) + ": JSON syntax error: " + what);
  } catch (const Json::exception& e) {
    // A number past double's range: "[json.exception.out_of_range.406]
    // number overflow parsing '1e400'".
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    if (e.id != 406 || open == std::string::npos || close <= open) return Corrupt(source + ": " + what);
    const std::string token = what.substr(open + 1, close - open - 1);
    const size_t at = text.find(token);
    return Corrupt(source + ":" + internal::LineColumn(text, at == std::string_view::npos ? 0 : at + 1) +
                   ": number " + token + " is out of range (beyond +-1.8e308)");
  }
}

/// A node of the document with its path, for messages.
class Node {
 public:
  Node(const Json& json, std::string source, std::string path)
      : json_(json), source_(std::move(source)), path_(std::move(path)) {}

  const Json& json() const { return json_; }

  Status Error(std::string_view message) const {
    std::string text = source_ + ": ";
    if (!path_.empty()) text += path_ + ": ";
    text.append(message);
    return Corrupt(std::move(text));
  }

  StatusOr<Node> Field(const std::string& name) const {
    if (!json_.is_object()) return Error("expected an object");
    auto it = json_.find(name);
    if (it == json_.end()) return Error("missing field \"" + name + "\"");
    return Node(*it, source_, path_.empty() ? name : path_ + "." + name);
  }

  bool Has(const std::string& name) const { return json_.is_object() && json_.contains(name); }

  /// OK when this object's "format" field is `expected` ("els-scene").
  Status ExpectFormat(const std::string& expected) const {
    ELS_ASSIGN_OR_RETURN(node, Field("format"));
    ELS_ASSIGN_OR_RETURN(format, node.String());
    if (format != expected) return node.Error("expected \"" + expected + "\", got \"" + format + "\"");
    return Status::Ok();
  }

  StatusOr<size_t> ArraySize() const {
    if (!json_.is_array()) return Error("expected an array, got " + TypeName());
    return json_.size();
  }

  Node At(size_t i) const { return Node(json_[i], source_, path_ + "[" + std::to_string(i) + "]"); }

  StatusOr<double> Number() const {
    if (!json_.is_number()) return Error("expected a number, got " + TypeName());
    return json_.get<double>();
  }

  StatusOr<std::string> String() const {
    if (!json_.is_string()) return Error("expected a string, got " + TypeName());
    return json_.get<std::string>();
  }

  /// An array of exactly `n` numbers.
  StatusOr<std::vector<double>> Numbers(size_t n) const {
    if (!json_.is_array() || json_.size() != n)
      return Error("expected an array of " + std::to_string(n) + " numbers, got " + TypeName());
    std::vector<double> values;
    for (size_t i = 0; i < n; ++i) {
      StatusOr<double> v = At(i).Number();
      if (!v.ok()) return v.status();
      values.push_back(*v);
    }
    return values;
  }

  /// An array of exactly `n` numbers, as floats.
  StatusOr<Eigen::VectorXf> Floats(size_t n) const {
    StatusOr<std::vector<double>> values = Numbers(n);
    if (!values.ok()) return values.status();
    return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXd>(values->data(), static_cast<Eigen::Index>(n)).cast<float>());
  }

  /// A string naming one of `names`, parsed by `parse`.
  template <typename Enum, typename ParseFn>
  StatusOr<Enum> Enumerated(std::span<const std::string> names, ParseFn parse) const {
    StatusOr<std::string> name = String();
    if (!name.ok()) return name.status();
    if (std::optional<Enum> value = parse(*name)) return *value;
    std::string expected;
    for (size_t i = 0; i < names.size(); ++i)
      expected += (i ? (i + 1 == names.size() ? " or " : ", ") : "") + ("\"" + names[i] + "\"");
    return Error("expected " + expected + ", got \"" + *name + "\"" + DidYouMean(*name, names));
  }

 private:
  std::string TypeName() const {
    if (json_.is_array()) return "an array of " + std::to_string(json_.size());
    return json_.type_name() == std::string("object") ? "an object" : std::string("a ") + json_.type_name();
  }

  const Json& json_;
  std::string source_;
  std::string path_;
};

}  // namespace els::json_reader
