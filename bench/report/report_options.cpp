#include "bench/report/report_options.hpp"

#include <charconv>
#include <system_error>

namespace smoothbench {

Expected<ReportOptions> parseFiguresOption(const std::string& text) {
  ReportOptions options;
  if (text == "all") {
    options.figures = ReportOptions::Figures::kAll;
  } else if (text == "tables") {
    options.figures = ReportOptions::Figures::kTables;
  } else if (text == "none") {
    options.figures = ReportOptions::Figures::kNone;
  } else {
    std::size_t count = 0;
    const char* end = text.data() + text.size();
    const auto [last, error] = std::from_chars(text.data(), end, count);
    if (text.empty() || error != std::errc() || last != end) {
      return Error{"--figures '" + text +
                   "': must be all, tables, none or a number of scenarios >= 0"};
    }
    options.figures = ReportOptions::Figures::kFirst;
    options.scenario_figures = count;
  }
  return options;
}

std::string figuresOptionHelp() {
  return "Figures in the report: all, tables (only the paper tables' and sweeps'), none, or N = "
         "the first N scenarios (name order) plus the tables'; default " +
         std::to_string(kDefaultScenarioFigures);
}

}  // namespace smoothbench
