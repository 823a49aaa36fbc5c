#include "bench/report/report_options.hpp"

#include <algorithm>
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

Expected<FigureDetails> parseFigureDetailsOption(const std::string& text) {
  FigureDetails details;
  if (text.empty() || text == "none") return details;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, end - pos);
    if (item == "polygons") {
      details.polygons = true;
    } else if (item == "combs") {
      details.combs = true;
    } else {
      return Error{"--figure-details '" + text + "': '" + item +
                   "' is not a detail; must be a comma list of polygons, combs (or none)"};
    }
    pos = end + 1;
  }
  return details;
}

std::string figureDetailsOptionHelp() {
  return "Details of the paths figures, a comma list: polygons (Bézier control polygons), combs "
         "(curvature combs), or none; default none";
}

}  // namespace smoothbench
