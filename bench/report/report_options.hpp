// What a report draws: `--figures all|tables|none|N` of `run`, `report` and `merge`.
#pragma once

#include <cstddef>
#include <string>

#include "bench/report/svg_figure.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// Scenarios that get figures (paths, curvature profile; 3D also the xz projection) when
/// --figures is not given: the first ones in name order. The tables' own figures are drawn
/// whatever the corpus size.
inline constexpr std::size_t kDefaultScenarioFigures = 20;

struct ReportOptions {
  enum class Figures {
    kAll,     // every scenario's figures and the tables'
    kFirst,   // the first `scenario_figures` scenarios (name order) and the tables'
    kTables,  // only the paper tables' and sweeps' figures
    kNone,    // no figure at all (tables of numbers only)
  };
  Figures figures = Figures::kFirst;
  std::size_t scenario_figures = kDefaultScenarioFigures;
  /// The solver comparisons are made against (`report --reference`); empty: the run's own
  /// (bench/report/report_context.hpp).
  std::string reference;
  /// `--figure-details`: what the paths figures draw beside the paths.
  FigureDetails details;
};

/// Parses the --figures value: "all", "tables", "none" or a count N >= 0 (kFirst with N);
/// the error names the value and the rule.
Expected<ReportOptions> parseFiguresOption(const std::string& text);

/// The --figures help text, for the commands that take it.
std::string figuresOptionHelp();

/// Parses the --figure-details value: a comma list of polygons and combs, or none (also "");
/// the error names the flag, the value and the rule.
Expected<FigureDetails> parseFigureDetailsOption(const std::string& text);
std::string figureDetailsOptionHelp();

}  // namespace smoothbench
