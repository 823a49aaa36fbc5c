// Text helpers shared by the report's sections: Markdown cells, file names, numbers.
#pragma once

#include <optional>
#include <string>

namespace smoothbench {

/// A Markdown table cell: pipes escaped, line breaks turned into spaces.
std::string markdownCell(const std::string& text);

/// `text` with every character outside [A-Za-z0-9_-] replaced by '_' (file names of figures).
std::string fileStem(const std::string& text);

/// Number as shown in report.md: 4 significant digits ("6.303", "0.1797", "1.2e+05"), "—" when
/// absent or not finite.
std::string formatReportNumber(const std::optional<double>& value);

/// Number as written in the report's CSV files: shortest round-trip form (formatNumber), empty
/// when absent.
std::string csvNumber(const std::optional<double>& value);

}  // namespace smoothbench
