// Reading JSON documents with errors that say where. A JsonCursor is one value of a parsed document
// together with its path in it ("rows[3].path[0].control_points[2]") and the document's name, so
// that every typed read that fails gives one message of the form
//
//   <source>: field '<path>' = <value>: <rule>
//
// (the value shortened to one line; "(missing)" for a member the object does not have; at the top
// level "<source>: top level = <value>: <rule>"). The scenario loader, the table definitions, the
// path reader and the results.json reader all read through it.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "solvers/expected.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

/// Documents are read with their members in file order (so that, e.g., diagnostics come back in
/// the order they were written, and "the first unknown key" is the first in the file).
using InputJson = nlohmann::ordered_json;

/// Parses a whole document. Errors: "<source>: empty file: expected one JSON object" for blank
/// text, "<source>: malformed JSON: <where and why>", and for a number literal beyond double range
/// (e.g. 1e999) "<source>: field '<path>' = 1e999: must be a finite number (overflows a double)".
Expected<InputJson> parseJsonDocument(std::string_view text, const std::string& source);

class JsonCursor {
 public:
  /// The top level of `root`, which must outlive every cursor made from it; `source` names the
  /// document in messages (usually its file name).
  JsonCursor(const InputJson& root, std::string source);

  /// The value; a null value for a missing member.
  const InputJson& value() const;
  /// "" at the top level, else e.g. "start.position[1]".
  const std::string& path() const { return path_; }
  const std::string& source() const { return *source_; }

  /// A member the object does not have (or a member of something that is not an object).
  bool missing() const { return value_ == nullptr; }
  /// Missing or JSON null.
  bool absent() const;
  bool isObject() const;
  bool isArray() const;
  /// Number of elements of an array (0 for anything else).
  std::size_t size() const;

  /// Member `key` (missing when absent or when this is not an object).
  JsonCursor member(std::string_view key) const;
  /// Element `index` of an array (missing when out of range or not an array).
  JsonCursor element(std::size_t index) const;

  /// "<source>: field '<path>' = <value>: <rule>".
  Error error(std::string_view rule) const;
  /// A message for a value that is not there: error("required, " + what).
  Error missingError(std::string_view what) const;

  /// Typed reads; the error names this field, its value and the rule.
  Expected<double> number(std::string_view rule = "must be a number") const;
  /// A number that is finite ("must be a number", then "must be a finite number").
  Expected<double> finiteNumber() const;
  /// A number, or one of the strings "nan", "inf", "-inf" (this project's non-finite numbers).
  Expected<double> numberOrNonFinite() const;
  Expected<long long> integer(std::string_view rule = "must be an integer") const;
  Expected<std::string> string(std::string_view rule = "must be a string") const;
  Expected<bool> boolean(std::string_view rule = "must be true or false") const;
  /// An array of 2 or 3 numbers (finite unless `allow_non_finite`: then also "nan", "inf",
  /// "-inf" or null, which reads as NaN). `dim` 0 accepts either size.
  Expected<Point> point(int dim = 0, bool allow_non_finite = false) const;

  /// Fails on the first member that is neither in `known` nor an extension key ("x-" prefix):
  /// "... = <value>: unknown key (known keys: a, b; prefix custom keys with 'x-')".
  Status checkKeys(std::initializer_list<std::string_view> known) const;

 private:
  JsonCursor(const InputJson* value, std::string path, std::shared_ptr<const std::string> src);
  std::string shownValue() const;

  const InputJson* value_;
  std::string path_;
  std::shared_ptr<const std::string> source_;
};

/// Text of a JSON value for a message: compact, cut to one short line.
std::string shortJsonText(const InputJson& value);

}  // namespace smoothbench
