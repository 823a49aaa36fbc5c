#include "bench/report/scenario_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/row_cells.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

std::optional<double> larger(double a, double b) {
  return std::max(a, b);
}

std::string rowLabel(const ResultRow& row) {
  std::string label = row.params.empty() ? row.solver : row.solver + " " + row.params;
  if (row.trial) label += " trial " + std::to_string(*row.trial);
  return label;
}

bool scenarioFiguresFor(const ReportOptions& options, std::size_t index) {
  switch (options.figures) {
    case ReportOptions::Figures::kAll:
      return true;
    case ReportOptions::Figures::kFirst:
      return index < options.scenario_figures;
    case ReportOptions::Figures::kTables:
    case ReportOptions::Figures::kNone:
      return false;
  }
  return false;
}

std::string figuresLine(const ReportOptions& options, std::size_t scenarios) {
  switch (options.figures) {
    case ReportOptions::Figures::kAll:
      return "Figures: every scenario's.";
    case ReportOptions::Figures::kFirst:
      if (options.scenario_figures >= scenarios) return "Figures: every scenario's.";
      return fmt::format(
          "Figures: the first {} of {} scenarios' (name order; `--figures all` draws every one).",
          options.scenario_figures, scenarios);
    case ReportOptions::Figures::kTables:
      return "Figures: only the paper tables' and sweeps' (`--figures tables`).";
    case ReportOptions::Figures::kNone:
      return "Figures: none (`--figures none`).";
  }
  return "";
}

}  // namespace

std::vector<ScenarioRows> scenariosOf(const std::vector<ResultRow>& rows) {
  std::map<std::string, ScenarioRows> by_name;
  for (const auto& row : rows) {
    ScenarioRows& scenario = by_name[row.scenario];
    if (scenario.rows.empty()) {
      scenario.name = row.scenario;
      scenario.dim = row.dim;
      scenario.degree = row.degree;
      scenario.tags = row.tags;
    }
    scenario.rows.push_back(&row);
  }
  std::vector<ScenarioRows> out;
  for (auto& [name, scenario] : by_name) out.push_back(std::move(scenario));
  return out;
}

std::string scenarioAnchor(const std::string& name) {
  return "scenario-" + fileStem(name);
}

void writeScenarioSection(const ScenarioRows& scenario, bool with_figures,
                          std::vector<OutputFile>& files, std::string& md,
                          const FigureDetails& details, const FigureStyles* styles) {
  md += fmt::format("<a id=\"{}\"></a>\n\n### `{}`\n\n", scenarioAnchor(scenario.name),
                    markdownCell(scenario.name));
  md += fmt::format("{}D, degree {}{}.\n\n", scenario.dim, scenario.degree,
                    scenario.tags.empty() ? "" : ", tags: " + markdownCell(scenario.tags));
  const auto any = [&](auto predicate) {
    return std::any_of(scenario.rows.begin(), scenario.rows.end(), predicate);
  };
  const bool trials = any([](const ResultRow* row) { return row->trial.has_value(); });
  const bool polylines = any([](const ResultRow* row) {
    return row->metrics && row->metrics->discrete_max_curvature.has_value();
  });
  const bool obstacles = any([](const ResultRow* row) {
    return !row->obstacles.empty() || (row->metrics && std::isfinite(row->metrics->clearance));
  });
  std::vector<std::string> titles = {"solver", "setting", "params"};
  if (trials) titles.push_back(columnTitle("trial"));
  for (const char* name : {"status", "feasible", "length", "max_curvature"}) {
    titles.push_back(columnTitle(name));
  }
  if (polylines) titles.push_back(columnTitle("discrete_max_curvature"));
  for (const char* name : {"bending_energy", "curvature_jumps"})
    titles.push_back(columnTitle(name));
  if (obstacles) {
    titles.push_back(columnTitle("clearance"));
    titles.push_back(columnTitle("collision_free"));
  }
  titles.push_back("position error (m)");
  titles.push_back("heading error (°)");
  titles.push_back(columnTitle("time_median_us"));
  md += fmt::format("| {} |\n|", fmt::join(titles, " | "));
  const std::size_t text_columns = trials ? 6 : 5;  // identity, status and feasible: left
  for (std::size_t i = 0; i < titles.size(); ++i) md += i < text_columns ? "---|" : "---:|";
  md += "\n";
  std::vector<LabelledPath> paths;
  std::vector<const ResultRow*> drawn;
  // Rows whose answer leaves a pose quantity free (e.g. the Dubins airplane's end pitch is its
  // climb angle): their status is marked and their message quoted under the table, so a pose
  // error in the table is read with its reason beside it.
  std::vector<const ResultRow*> noted;
  for (const ResultRow* row : scenario.rows) {
    const auto& m = row->metrics;
    const bool leaves_free = row->message.find(kLeftFreeClause) != std::string::npos;
    if (leaves_free) noted.push_back(row);
    // A metric the path does not define (a kinked polyline's κmax) is "—", never 0.
    const auto metric = [&](const char* name) -> std::optional<double> {
      if (!m || !definesMetric(*row, name)) return std::nullopt;
      return resultNumber(*row, name);
    };
    std::vector<std::string> cells = {markdownCell(row->solver), markdownCell(row->setting),
                                      row->params.empty() ? "—" : markdownCell(row->params)};
    if (trials) cells.push_back(row->trial ? std::to_string(*row->trial) : "—");
    cells.push_back(markdownCell(row->status) + (leaves_free ? " †" : ""));
    cells.push_back(isFeasible(*row) ? "yes" : "no");
    cells.push_back(formatReportNumber(metric("length")));
    cells.push_back(formatReportNumber(metric("max_curvature")));
    if (polylines) cells.push_back(formatReportNumber(metric("discrete_max_curvature")));
    cells.push_back(formatReportNumber(metric("bending_energy")));
    cells.push_back(m ? std::to_string(m->curvature_jumps) : "—");
    if (obstacles) {
      cells.push_back(formatReportNumber(metric("clearance")));
      cells.push_back(!m || !m->collision_free ? "—" : (*m->collision_free ? "yes" : "no"));
    }
    cells.push_back(formatReportNumber(m ? larger(m->start_position_error, m->goal_position_error)
                                         : std::nullopt));
    cells.push_back(formatReportNumber(
        m ? larger(m->start_heading_error_deg, m->goal_heading_error_deg) : std::nullopt));
    cells.push_back(timeCell(*row));
    md += fmt::format("| {} |\n", fmt::join(cells, " | "));
    if (m && !row->path.empty()) drawn.push_back(row);
  }
  md += "\n";
  for (const ResultRow* row : noted) {
    md += fmt::format("† {} ({}): {}\n\n", markdownCell(row->solver),
                      row->params.empty() ? markdownCell(row->setting) : markdownCell(row->params),
                      markdownCell(row->message));
  }
  if (!with_figures || drawn.empty()) return;
  // One trial's paths (they share its planned waypoints); the trials' spread is in the boxes.
  const std::string trial = keepFirstTrial(drawn);
  for (const ResultRow* row : drawn) {
    paths.push_back({rowLabel(*row), row->path, row->solver, row->params});
  }
  const std::string stem = "figures/scenario-" + fileStem(scenario.name);
  const std::string title = scenario.name + ": " + pathsFigureContents(details) + trial;
  PathsFigureOptions figure;
  figure.details = details;
  figure.styles = styles;
  figure.poses = scenarioPoses(drawn);
  figure.obstacles = drawn.front()->obstacles;
  files.push_back({stem + "-paths.svg", pathsFigure(title, paths, PathProjection::kXY, figure)});
  md += fmt::format("![{0} paths]({1}-paths.svg)\n\n", markdownCell(scenario.name), stem);
  if (scenario.dim == 3) {
    files.push_back(
        {stem + "-paths-xz.svg", pathsFigure(title, paths, PathProjection::kXZ, figure)});
    md += fmt::format("![{0} paths, xz]({1}-paths-xz.svg)\n\n", markdownCell(scenario.name), stem);
  }
  files.push_back(
      {stem + "-curvature.svg",
       curvatureProfileFigure(scenario.name + ": curvature profiles κ(s)" + trial, paths, styles)});
  md += fmt::format("![{0} curvature]({1}-curvature.svg)\n\n", markdownCell(scenario.name), stem);
}

void renderScenariosSection(const ReportContext& context, SectionOutput& out) {
  std::string& md = out.markdown;
  md += figuresLine(context.options, context.corpus.size()) +
        " Numbers: 4 significant digits (results.csv has them all); position and heading errors "
        "are the larger of start and goal; \"—\" where a row has no measured path or its path "
        "does not define the metric (a kinked polyline's κmax and ∫κ²ds: its discrete κmax is "
        "beside them); a median time followed by (±N%) has a 95% confidence interval reaching N% "
        "from it (wider than ±10%: an imprecise time). Clearance and collision-free are shown for scenarios with obstacles.\n\n";
  const std::size_t shown = std::min(context.corpus.size(), kMaxScenarioSections);
  if (shown < context.corpus.size()) {
    md += fmt::format(
        "Sections of the first {} of {} scenarios (name order); results.csv has every row, and "
        "the verdicts below cover every scenario.\n\n",
        shown, context.corpus.size());
  }
  for (std::size_t i = 0; i < shown; ++i) {
    const ScenarioRows& scenario = context.corpus[i];
    writeScenarioSection(scenario, scenarioFiguresFor(context.options, i), out.files, md,
                         context.options.details, &context.styles);
    std::size_t feasible = 0;
    for (const ResultRow* row : scenario.rows) feasible += isFeasible(*row) ? 1 : 0;
    out.index.push_back(fmt::format("[{}](#{}): {}D, degree {}, {} of {} rows feasible",
                                    markdownCell(scenario.name), scenarioAnchor(scenario.name),
                                    scenario.dim, scenario.degree, feasible, scenario.rows.size()));
  }
}

}  // namespace smoothbench
