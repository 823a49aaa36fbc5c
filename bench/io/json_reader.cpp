#include "bench/io/json_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/io/json_output.hpp"

namespace smoothbench {
namespace {

using json = InputJson;

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string member(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// nlohmann reports an overflowing literal such as 1e999 as a parse error without saying where it
// is in the document. This SAX pass replays the document and records the field path at the error.
class PathAtParseError {
 public:
  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const std::string&) { return value(); }
  bool string(std::string&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool start_object(std::size_t) {
    frames_.push_back(Frame{false, 0, ""});
    return true;
  }
  bool key(std::string& name) {
    frames_.back().key = name;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    frames_.push_back(Frame{true, 0, ""});
    return true;
  }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
    path_ = currentPath();
    return false;
  }

  const std::string& path() const { return path_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;
    std::string key;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  std::string currentPath() const {
    std::string out;
    for (const auto& frame : frames_) {
      out = frame.is_array ? indexed(out, frame.count) : member(out, frame.key);
    }
    return out;
  }

  std::vector<Frame> frames_;
  std::string path_;
};

std::string withoutExceptionPrefix(const std::string& what) {
  // "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
  if (!what.empty() && what.front() == '[') {
    const auto end = what.find("] ");
    if (end != std::string::npos) return what.substr(end + 2);
  }
  return what;
}

bool isBlank(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

const json& nullJson() {
  static const json null_value;
  return null_value;
}

}  // namespace

Expected<json> parseJsonDocument(std::string_view text, const std::string& source) {
  if (isBlank(text)) return Error{source + ": empty file: expected one JSON object"};
  try {
    return json::parse(text);
  } catch (const json::out_of_range& e) {
    // A number literal beyond double range (e.g. 1e999): name the field it sits in.
    PathAtParseError locator;
    json::sax_parse(text, &locator);
    const std::string message = withoutExceptionPrefix(e.what());
    const auto quote = message.find('\'');
    const std::string literal = quote == std::string::npos
                                    ? message
                                    : message.substr(quote + 1, message.rfind('\'') - quote - 1);
    return Error{source + ": field '" + (locator.path().empty() ? "(top level)" : locator.path()) +
                 "' = " + literal + ": must be a finite number (overflows a double)"};
  } catch (const json::exception& e) {
    return Error{source + ": malformed JSON: " + withoutExceptionPrefix(e.what())};
  }
}

std::string shortJsonText(const json& value) {
  // Keep messages one short line even for a huge array.
  constexpr std::size_t kMaxShown = 80;
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
  return text;
}

JsonCursor::JsonCursor(const json& root, std::string source)
    : value_(&root), source_(std::make_shared<const std::string>(std::move(source))) {}

JsonCursor::JsonCursor(const json* value, std::string path,
                       std::shared_ptr<const std::string> source)
    : value_(value), path_(std::move(path)), source_(std::move(source)) {}

const json& JsonCursor::value() const {
  return value_ ? *value_ : nullJson();
}

bool JsonCursor::absent() const {
  return !value_ || value_->is_null();
}

bool JsonCursor::isObject() const {
  return value_ && value_->is_object();
}

bool JsonCursor::isArray() const {
  return value_ && value_->is_array();
}

std::size_t JsonCursor::size() const {
  return isArray() ? value_->size() : 0;
}

JsonCursor JsonCursor::member(std::string_view key) const {
  const InputJson* found = nullptr;
  if (isObject()) {
    const auto it = value_->find(std::string(key));
    if (it != value_->end()) found = &*it;
  }
  return JsonCursor(found, smoothbench::member(path_, key), source_);
}

JsonCursor JsonCursor::element(std::size_t index) const {
  const InputJson* found = index < size() ? &(*value_)[index] : nullptr;
  return JsonCursor(found, indexed(path_, index), source_);
}

std::string JsonCursor::shownValue() const {
  return value_ ? shortJsonText(*value_) : "(missing)";
}

Error JsonCursor::error(std::string_view rule) const {
  if (path_.empty())
    return Error{fmt::format("{}: top level = {}: {}", *source_, shownValue(), rule)};
  return Error{fmt::format("{}: field '{}' = {}: {}", *source_, path_, shownValue(), rule)};
}

Error JsonCursor::missingError(std::string_view what) const {
  return error(fmt::format("required, {}", what));
}

Expected<double> JsonCursor::number(std::string_view rule) const {
  if (!value_ || !value_->is_number()) return error(rule);
  return value_->get<double>();
}

Expected<double> JsonCursor::finiteNumber() const {
  auto value = number();
  if (!value) return value;
  if (!std::isfinite(*value)) return error("must be a finite number");
  return value;
}

Expected<double> JsonCursor::numberOrNonFinite() const {
  if (value_ && value_->is_number()) return value_->get<double>();
  if (value_ && value_->is_string()) {
    if (const auto special = nonFiniteFromText(value_->get<std::string>())) return *special;
  }
  return error("must be a number or one of \"nan\", \"inf\", \"-inf\"");
}

Expected<long long> JsonCursor::integer(std::string_view rule) const {
  if (!value_ || !value_->is_number_integer()) return error(rule);
  return value_->get<long long>();
}

Expected<std::string> JsonCursor::string(std::string_view rule) const {
  if (!value_ || !value_->is_string()) return error(rule);
  return value_->get<std::string>();
}

Expected<bool> JsonCursor::boolean(std::string_view rule) const {
  if (!value_ || !value_->is_boolean()) return error(rule);
  return value_->get<bool>();
}

Expected<Point> JsonCursor::point(int dim, bool allow_non_finite) const {
  const std::size_t count = size();
  if (!isArray() || count < 2 || count > 3) return error("must be a point [x, y] or [x, y, z]");
  if (dim != 0 && count != static_cast<std::size_t>(dim)) {
    return error(fmt::format("must have {} coordinates", dim));
  }
  Point out(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const JsonCursor coordinate = element(i);
    Expected<double> value = Error{""};
    if (!allow_non_finite) {
      value = coordinate.finiteNumber();
    } else if (coordinate.absent()) {
      value = std::nan("");  // how non-finite coordinates were written before the strings
    } else {
      value = coordinate.numberOrNonFinite();
    }
    if (!value) return Error{value.error()};
    out[static_cast<Eigen::Index>(i)] = *value;
  }
  return out;
}

Status JsonCursor::checkKeys(std::initializer_list<std::string_view> known) const {
  if (!isObject()) return okStatus();
  for (const auto& [key, value] : value_->items()) {
    if (key.rfind("x-", 0) == 0) continue;  // extension keys are free for users and tools
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    return member(key).error(fmt::format(
        "unknown key (known keys: {}; prefix custom keys with 'x-')", fmt::join(known, ", ")));
  }
  return okStatus();
}

}  // namespace smoothbench
