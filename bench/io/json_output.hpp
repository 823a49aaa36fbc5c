// The conventions of every JSON this project writes (results.json, `solve`, `list`):
//  - Objects are nlohmann::ordered_json, so keys appear in the documented order (assign one to a
//    plain nlohmann::json when sorted keys are wanted; the values are the same).
//  - Numbers: a finite double is written in its shortest round-trip form (parsing the text gives
//    back the identical double). JSON has no NaN or infinity: those are the strings "nan", "inf"
//    and "-inf" (so a +inf curvature stays representable), and null means "absent" (no value,
//    e.g. a metric that does not apply). Readers accept the same (JsonCursor::numberOrNonFinite).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace smoothbench {

using OutputJson = nlohmann::ordered_json;

/// A finite double as a JSON number; NaN, +inf, -inf as "nan", "inf", "-inf".
OutputJson numberToJson(double value);
/// null when empty, else numberToJson(*value).
OutputJson numberToJson(const std::optional<double>& value);
/// The value of "nan", "inf" or "-inf"; empty for any other text.
std::optional<double> nonFiniteFromText(std::string_view text);

/// One line, no spaces (invalid UTF-8 replaced rather than thrown on).
std::string dumpCompact(const OutputJson& value);

/// Text of `value` with each top-level member of an object on its own line and every value
/// compact, e.g. {\n  "a": [[0.0,1.0]],\n  "b": 2\n} — readable yet short (dump(2) would put every
/// coordinate on its own line). Non-objects are dumped compactly. No trailing newline.
std::string dumpOneMemberPerLine(const OutputJson& value);

}  // namespace smoothbench
