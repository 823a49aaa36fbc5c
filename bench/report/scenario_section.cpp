#include "bench/report/scenario_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

#include "bench/report/report_text.hpp"
#include "bench/report/svg_figure.hpp"

namespace smoothbench {
namespace {

std::optional<double> larger(double a, double b) {
  return std::max(a, b);
}

std::string rowLabel(const ResultRow& row) {
  return row.params.empty() ? row.solver : row.solver + " " + row.params;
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
                          std::vector<OutputFile>& files, std::string& md) {
  md += fmt::format("<a id=\"{}\"></a>\n\n### `{}`\n\n", scenarioAnchor(scenario.name),
                    markdownCell(scenario.name));
  md += fmt::format("{}D, degree {}{}.\n\n", scenario.dim, scenario.degree,
                    scenario.tags.empty() ? "" : ", tags: " + markdownCell(scenario.tags));
  md +=
      "| solver | setting | params | status | length (m) | κmax (1/m) | ∫κ²ds (1/m) | curvature "
      "jumps | position error (m) | heading error (°) | time (µs, median) |\n"
      "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<LabelledPath> paths;
  // Rows whose answer leaves a pose quantity free (e.g. the Dubins airplane's end pitch is its
  // climb angle): their status is marked and their message quoted under the table, so a pose
  // error in the table is read with its reason beside it.
  std::vector<const ResultRow*> noted;
  for (const ResultRow* row : scenario.rows) {
    const auto& m = row->metrics;
    const bool leaves_free = row->message.find(kLeftFreeClause) != std::string::npos;
    if (leaves_free) noted.push_back(row);
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", markdownCell(row->solver),
        markdownCell(row->setting), row->params.empty() ? "—" : markdownCell(row->params),
        markdownCell(row->status) + (leaves_free ? " †" : ""),
        formatReportNumber(m ? std::optional(m->length) : std::nullopt),
        formatReportNumber(m ? std::optional(m->max_curvature) : std::nullopt),
        formatReportNumber(m ? std::optional(m->bending_energy) : std::nullopt),
        m ? std::to_string(m->curvature_jumps) : "—",
        formatReportNumber(m ? larger(m->start_position_error, m->goal_position_error)
                             : std::nullopt),
        formatReportNumber(m ? larger(m->start_heading_error_deg, m->goal_heading_error_deg)
                             : std::nullopt),
        formatReportNumber(row->time_median_us));
    if (m && !row->path.empty()) paths.push_back({rowLabel(*row), row->path});
  }
  md += "\n";
  for (const ResultRow* row : noted) {
    md += fmt::format("† {} ({}): {}\n\n", markdownCell(row->solver),
                      row->params.empty() ? markdownCell(row->setting) : markdownCell(row->params),
                      markdownCell(row->message));
  }
  if (!with_figures || paths.empty()) return;
  const std::string stem = "figures/scenario-" + fileStem(scenario.name);
  const std::string title = scenario.name + ": paths, control polygons (dashed), curvature combs";
  files.push_back({stem + "-paths.svg", pathsFigure(title, paths)});
  md += fmt::format("![{0} paths]({1}-paths.svg)\n\n", markdownCell(scenario.name), stem);
  if (scenario.dim == 3) {
    files.push_back({stem + "-paths-xz.svg", pathsFigure(title, paths, PathProjection::kXZ)});
    md += fmt::format("![{0} paths, xz]({1}-paths-xz.svg)\n\n", markdownCell(scenario.name), stem);
  }
  files.push_back({stem + "-curvature.svg",
                   curvatureProfileFigure(scenario.name + ": curvature profiles κ(s)", paths)});
  md += fmt::format("![{0} curvature]({1}-curvature.svg)\n\n", markdownCell(scenario.name), stem);
}

}  // namespace smoothbench
