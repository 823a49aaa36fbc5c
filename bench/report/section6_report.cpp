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

constexpr int kSamplesPerSegment = 60;
constexpr int kCircleSamples = 72;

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

// Points of a path projected on coordinates (a, b).
std::vector<PlotPoint> sampled(const Path& path, int a, int b) {
  std::vector<PlotPoint> points;
  for (const Segment& segment : path.segments) {
    const bool line = std::holds_alternative<LineSegment>(segment);
    const int samples = line ? 1 : kSamplesPerSegment;
    for (int i = points.empty() ? 0 : 1; i <= samples; ++i) {
      const Point p = segmentPoint(segment, static_cast<double>(i) / samples);
      points.push_back({p[a], p[b]});
    }
  }
  return points;
}

std::vector<PlotPoint> circle(const Obstacle& obstacle, int a, int b) {
  std::vector<PlotPoint> points;
  for (int i = 0; i <= kCircleSamples; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kCircleSamples;
    points.push_back({obstacle.center[a] + obstacle.radius * std::cos(angle),
                      obstacle.center[b] + obstacle.radius * std::sin(angle)});
  }
  return points;
}

std::string sceneFigure(const std::string& title, const std::vector<const ResultRow*>& rows,
                        const ResultRow& first, int a, int b) {
  const char* axis[] = {"x (m)", "y (m)", "z (m)"};
  SvgFigure figure(title, axis[a], axis[b]);
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  const auto extend = [&](const std::vector<PlotPoint>& points) {
    for (const PlotPoint& p : points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
      y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
    }
  };
  std::vector<std::vector<PlotPoint>> obstacles, paths;
  for (const Obstacle& obstacle : first.obstacles) {
    obstacles.push_back(circle(obstacle, a, b));
    extend(obstacles.back());
  }
  const std::vector<PlotPoint> polyline = sampled(first.planned_path, a, b);
  extend(polyline);
  for (const ResultRow* row : rows) {
    paths.push_back(sampled(row->path, a, b));
    extend(paths.back());
  }
  if (!(x_min <= x_max)) x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  const double pad = 0.05 * std::max({x_max - x_min, y_max - y_min, 1e-9});
  figure.setBounds(x_min - pad, x_max + pad, y_min - pad, y_max + pad, true);
  for (const auto& outline : obstacles) figure.addPolyline(outline, "#555555", 1.2, false, 0.9);
  if (!first.obstacles.empty()) figure.addLegendEntry("obstacles", "#555555", false);
  if (!polyline.empty()) {
    figure.addPolyline(polyline, "#2ca02c", 1.4, true);
    for (const PlotPoint& p : sampled(first.planned_path, a, b)) {
      figure.addMarker(p, "#2ca02c", "circle");
    }
    figure.addLegendEntry("RRT* polyline", "#2ca02c", false);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string& color = plotColor(k);
    figure.addPolyline(paths[k], color, 2.0, false);
    figure.addLegendEntry(rows[k]->solver + (rows[k]->params.empty() ? "" : " " + rows[k]->params),
                          color, false);
  }
  return figure.render();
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
                         std::string& md, bool figures) {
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
    const std::string stem = "section6-" + sceneFileStem(scenario);
    files.emplace_back("figures/" + stem + "-xy.svg",
                       sceneFigure(scenario + ": paths, obstacles" +
                                       (first.planned_path.empty() ? "" : ", RRT* polyline") +
                                       (first.dim == 3 ? " (xy projection)" : ""),
                                   drawn, first, 0, 1));
    md += fmt::format("![{0} xy](figures/{0}-xy.svg)\n\n", stem);
    if (first.dim == 3) {
      files.emplace_back("figures/" + stem + "-xz.svg",
                         sceneFigure(scenario + ": xz projection", drawn, first, 0, 2));
      md += fmt::format("![{0} xz](figures/{0}-xz.svg)\n\n", stem);
    }
  }
}

void renderSection6Section(const ReportContext& context, SectionOutput& out) {
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  writeSection6Report(context.results.rows, files, out.markdown,
                      context.options.figures != ReportOptions::Figures::kNone);
  for (auto& [relative, content] : files) out.files.push_back({relative, std::move(content)});
}

}  // namespace smoothbench
