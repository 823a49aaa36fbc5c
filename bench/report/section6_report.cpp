#include "bench/report/section6_report.hpp"

#include "bench/report/report_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "bench/report/report_text.hpp"
#include "bench/report/svg_figure.hpp"

namespace smoothbench {
namespace {

bool inSection6(const ResultRow& row) {
  if (!row.obstacles.empty() || !row.planned_path.empty()) return true;
  std::istringstream tags(row.tags);
  std::string tag;
  while (tags >> tag) {
    if (tag == "section6") return true;
  }
  return false;
}

bool isMeasured(const ResultRow& row) {
  return (row.status == "ok" || row.status == "inaccurate_metric") && row.metrics.has_value();
}

std::string tableCell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c != '\n' && c != '\r') {
      out += c;
    }
  }
  return out;
}

std::string number(const std::optional<double>& value) {
  return formatReportNumber(value);
}

std::string sceneFigure(const std::string& title, const std::vector<const ResultRow*>& rows,
                        const ResultRow& first, bool xz, const FigureDetails& details,
                        const FigureStyles& styles) {
  std::vector<LabelledPath> paths;
  for (const ResultRow* row : rows) {
    paths.push_back({row->solver + (row->params.empty() ? "" : " " + row->params), row->path,
                     row->solver, row->params});
  }
  PathsFigureOptions options;
  options.details = details;
  options.styles = &styles;
  options.poses = scenarioPoses(rows);
  if (!first.planned_path.empty()) {
    // The waypoints are the planned polyline's vertices, also when no row was measured.
    std::erase_if(options.poses,
                  [](const FigurePose& p) { return p.kind == FigurePose::Kind::kWaypoint; });
    const Path& planned = first.planned_path;
    for (std::size_t i = 0; i + 1 < planned.segments.size(); ++i) {
      options.poses.push_back(
          {FigurePose::Kind::kWaypoint, segmentPoint(planned.segments[i], 1.0), {}});
    }
  }
  options.obstacles = first.obstacles;
  options.planned = first.planned_path;
  // The title names the projection itself.
  return pathsFigure(title, paths, xz ? PathProjection::kXZ : PathProjection::kXY, options);
}

// The scene's figure names keep their own spelling (non-alphanumerics become '-').
std::string sceneFileStem(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '-';
  }
  return out;
}

}  // namespace

void writeSection6Report(const std::vector<ResultRow>& rows,
                         std::vector<std::pair<std::filesystem::path, std::string>>& files,
                         std::string& md, bool figures, const FigureDetails& details) {
  const FigureStyles styles = figureStylesOf(rows);
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ResultRow*>> by_scenario;
  for (const ResultRow& row : rows) {
    if (!inSection6(row)) continue;
    if (!by_scenario.count(row.scenario)) order.push_back(row.scenario);
    by_scenario[row.scenario].push_back(&row);
  }
  if (order.empty()) return;  // nothing of section 6 in this run: no section
  md +=
      "The paper's section 6 (Figs. 9–14): every solver on the same waypoints and obstacles. "
      "κmax is the exact maximum curvature of the curve; for a polyline (ompl-smoothing, made of "
      "line segments) it is 0 on the segments and unbounded at the kinks, so it is not shown and "
      "the discrete κmax column gives the largest "
      "curvature of the circle through three consecutive vertices instead — a different "
      "quantity, not comparable with κmax. Clearance is the least distance to an obstacle's "
      "surface (negative inside). Planning time is the scenario's RRT* run, once, before any "
      "solver; smoothing time is the solve alone (median, µs).\n\n";
  for (const std::string& scenario : order) {
    const auto& scenario_rows = by_scenario[scenario];
    const ResultRow& first = *scenario_rows.front();
    md += "### " + scenario + "\n\n";
    if (!first.planned_path.empty()) {
      md += fmt::format("RRT* polyline: {} vertices, planning time {} µs.\n\n",
                        first.planned_path.segments.size() + 1, number(first.planning_time_us));
    }
    md +=
        "| solver | params | status | segments | length (m) | κmax (1/m) | discrete κmax "
        "(polyline, 1/m) | curvature jumps | clearance (m) | collision-free | planning time (µs) "
        "| smoothing time (µs) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<const ResultRow*> drawn;
    for (const ResultRow* row : scenario_rows) {
      const bool measured = isMeasured(*row);
      const PathMetrics* m = measured ? &*row->metrics : nullptr;
      std::string status = row->status;
      if (!measured && !row->message.empty()) status += ": " + row->message;
      md += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", tableCell(row->solver),
          tableCell(row->params), tableCell(status),
          row->path.empty() ? std::string("—") : std::to_string(row->path.segments.size()),
          m ? number(m->length) : "—",
          m && !m->discrete_max_curvature ? number(m->max_curvature) : "—",
          m ? number(m->discrete_max_curvature) : "—", m ? std::to_string(m->curvature_jumps) : "—",
          m ? number(m->clearance) : "—",
          m && m->collision_free ? (*m->collision_free ? "yes" : "no") : "—",
          number(row->planning_time_us), number(row->time_median_us));
      if (measured && !row->path.empty()) drawn.push_back(row);
    }
    md += "\n";
    if (!figures) continue;
    const std::string trial = keepFirstTrial(drawn);
    const ResultRow& scene = drawn.empty() ? first : *drawn.front();  // the drawn trial's plan
    const std::string stem = "section6-" + sceneFileStem(scenario);
    files.emplace_back(
        "figures/" + stem + "-xy.svg",
        sceneFigure(scenario + ": paths, obstacles" +
                        (first.planned_path.empty() ? "" : ", RRT* polyline") + trial,
                    drawn, scene, false, details, styles));
    md += fmt::format("![{0} xy](figures/{0}-xy.svg)\n\n", stem);
    if (first.dim == 3) {
      files.emplace_back("figures/" + stem + "-xz.svg",
                         sceneFigure(scenario + trial, drawn, scene, true, details, styles));
      md += fmt::format("![{0} xz](figures/{0}-xz.svg)\n\n", stem);
    }
  }
}

void renderSection6Section(const ReportContext& context, SectionOutput& out) {
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  writeSection6Report(context.results.rows, files, out.markdown,
                      context.options.figures != ReportOptions::Figures::kNone,
                      context.options.details);
  for (auto& [relative, content] : files) out.files.push_back({relative, std::move(content)});
}

}  // namespace smoothbench
