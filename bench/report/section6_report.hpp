// The "Section 6" part of report.md (the paper's section 6: C2 chains through waypoints, obstacle
// avoidance, RRT* smoothing; Figs. 9–14): for every scenario in it, a table of every solver's row
// and SVG figures of the paths among the obstacles.
//
// A scenario belongs to the section when any of its rows has obstacles or a planned polyline, or
// carries the tag "section6" (the waypoint scenes without obstacles, e.g. Fig. 9).
//
// Table columns: solver, params, status, segments, length, κmax (the curve's, exact),
// discrete κmax (polylines only: three-point circle fit at the vertices, a different quantity,
// labelled as such), curvature jumps, clearance, collision-free, planning time (the scenario's
// RRT*, once, the same for every row), smoothing time (time_median_us of the solve). Figures
// (figures/section6-<scenario>-xy.svg, and -xz.svg for 3D): the ok paths, obstacles as circles
// (3D: spheres project to circles of their radius in xy and xz), the planned polyline dashed.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/report/svg_figure.hpp"
#include "bench/results/results.hpp"

namespace smoothbench {

/// Appends the section's body to `md` (an introduction and one subsection per scenario; nothing
/// when no row belongs to it) and, when `figures` (not `--figures none`), its figures to `files`
/// (path relative to the report directory, content) with their links in `md`. Deterministic: the
/// same rows give the same text. The figures mark start, goal and the planned waypoints, fill the
/// obstacles and style each configuration as every figure of the run does (figureStylesOf(rows));
/// `details` adds control polygons and curvature combs.
void writeSection6Report(const std::vector<ResultRow>& rows,
                         std::vector<std::pair<std::filesystem::path, std::string>>& files,
                         std::string& md, bool figures = true, const FigureDetails& details = {});

}  // namespace smoothbench
