#include "bench/io/json_output.hpp"

#include <cmath>
#include <limits>

namespace smoothbench {

OutputJson numberToJson(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

OutputJson numberToJson(const std::optional<double>& value) {
  return value ? numberToJson(*value) : OutputJson(nullptr);
}

std::optional<double> nonFiniteFromText(std::string_view text) {
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  return std::nullopt;
}

std::string dumpCompact(const OutputJson& value) {
  return value.dump(-1, ' ', false, OutputJson::error_handler_t::replace);
}

std::string dumpOneMemberPerLine(const OutputJson& value) {
  if (!value.is_object()) return dumpCompact(value);
  if (value.empty()) return "{}";
  std::string out = "{";
  bool first = true;
  for (const auto& [key, member] : value.items()) {
    out += first ? "\n  " : ",\n  ";
    first = false;
    out += dumpCompact(OutputJson(key)) + ": " + dumpCompact(member);
  }
  return out + "\n}";
}

}  // namespace smoothbench
