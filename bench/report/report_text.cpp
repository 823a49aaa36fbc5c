#include "bench/report/report_text.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solvers/parameters.hpp"

namespace smoothbench {

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string fileStem(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

std::string formatReportNumber(const std::optional<double>& value) {
  const double number = value.value_or(std::nan(""));
  if (!std::isfinite(number)) return "—";
  return fmt::format("{:.4g}", number);
}

std::string csvNumber(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string();
}

}  // namespace smoothbench
