// A small SVG writer for the report's figures (no external plotting library): a plot area with
// axes, ticks, polylines, markers and a legend, mapped from data coordinates. Output is
// deterministic: coordinates are printed with 2 decimals, in insertion order.
//
// Style (bench/README.md, "The report"): every configuration (solver + params) of a run has one
// style in every figure: its solver's colour from the Okabe–Ito colour-blind-safe palette and a
// dash pattern per setting of that solver; no two series of one figure share both (a clash moves
// the later one to the next free pattern). Four or more settings of one solver in a figure (a
// weight or bound sweep) are drawn as a sequential ramp of the solver's colour, dark to light in
// the swept parameter's order, with one legend entry and a colour bar. The legend wraps into
// columns beside the plot and the canvas widens to hold them; labels are shortened with "…".
//
// Figures built on it:
//  - pathsFigure: paths overlaid in the xy plane (3D paths projected onto xy, or onto xz), with
//    start and goal (and planned waypoints) marked with their headings, obstacles filled; each
//    Bézier segment's control polygon (dashed) and a curvature comb (normals scaled by κ) only
//    when asked (FigureDetails, `--figure-details polygons,combs`).
//  - curvatureProfileFigure: κ(s) against arc length s, one line per path; the κ axis is
//    logarithmic when the paths' peaks span more than 100× (one kinked path would flatten the
//    rest).
//  - tradeoffFigure: length against max curvature for a weight sweep (a line through the sweep
//    points) with other solvers as single points and series (e.g. the length–curvature frontier
//    traced by a sweep of the bound K) as dashed lines.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "solvers/path.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

struct ResultRow;

struct PlotPoint {
  double x = 0.0;
  double y = 0.0;
};

/// A line's look: colour and SVG dash array ("" for solid).
struct SeriesStyle {
  std::string color;
  std::string dash;
  bool operator==(const SeriesStyle&) const = default;
};

/// Where the legend and canvas ended up (for checks that nothing runs off the canvas).
struct FigureLayout {
  double canvas_width = 0, canvas_height = 0;
  double legend_left = 0, legend_top = 0, legend_right = 0, legend_bottom = 0;
  std::size_t legend_columns = 0;
};

class SvgFigure {
 public:
  SvgFigure(std::string title, std::string x_label, std::string y_label);

  /// A logarithmic y axis (call before setBounds; bounds then must be positive). Values at or
  /// below the lower bound are drawn on it.
  void setLogY(bool log_y) { log_y_ = log_y; }
  bool logY() const { return log_y_; }
  /// Data range shown; when equal_aspect, one data unit has the same length on both axes.
  void setBounds(double x_min, double x_max, double y_min, double y_max, bool equal_aspect);
  void addPolyline(const std::vector<PlotPoint>& points, const std::string& color, double width,
                   bool dashed, double opacity = 1.0);
  void addStyledPolyline(const std::vector<PlotPoint>& points, const SeriesStyle& style,
                         double width, double opacity = 1.0);
  /// A closed filled outline (e.g. an obstacle), semi-transparent.
  void addFilledPolygon(const std::vector<PlotPoint>& points, const std::string& fill,
                        double fill_opacity, const std::string& stroke);
  /// Separate short lines (e.g. comb teeth), drawn as one path element.
  void addSegments(const std::vector<std::pair<PlotPoint, PlotPoint>>& lines,
                   const std::string& color, double width, double opacity);
  /// shape: "circle", "square", "triangle" or "diamond".
  void addMarker(PlotPoint point, const std::string& color, const std::string& shape);
  /// A pose: a marker ("circle" start, "square" goal, "diamond" waypoint; hollow unless filled)
  /// and, when `direction` is non-zero, a short arrow along it (fixed length on the canvas).
  void addPose(PlotPoint point, PlotPoint direction, const std::string& shape, bool filled);
  void addLegendEntry(const std::string& label, const std::string& color, bool marker,
                      const std::string& shape = "circle");
  void addLegendLine(const std::string& label, const SeriesStyle& style);
  /// A legend entry with a colour bar of `colors` (a ramp, first to last).
  void addLegendRamp(const std::string& label, const std::vector<std::string>& colors);
  /// A legend entry for a pose marker (see addPose).
  void addLegendPose(const std::string& label, const std::string& shape, bool filled);
  /// A text label at a data point; anchor "start", "middle" or "end"; drawn unclipped.
  void addText(PlotPoint point, const std::string& text, const std::string& anchor = "middle");

  FigureLayout layout() const;
  std::string render() const;

 private:
  struct Legend {
    std::string label, color, shape, dash;
    bool marker = false;
    std::vector<std::string> ramp;
    bool pose = false, filled = false;
  };
  double px(double x) const;
  double py(double y) const;
  std::string title_, x_label_, y_label_;
  bool log_y_ = false;
  double x_min_ = 0, x_max_ = 1, y_min_ = 0, y_max_ = 1;  // y in log10 when log_y_
  double plot_left_ = 70, plot_top_ = 40, plot_width_ = 520, plot_height_ = 400;
  std::vector<std::string> body_;    // elements in data coordinates already mapped
  std::vector<std::string> labels_;  // text elements, drawn over the plot, unclipped
  std::vector<Legend> legend_;
};

/// Escapes &, <, >, " for SVG text and attributes.
std::string escapeXml(const std::string& text);

/// The nth colour of the Okabe–Ito palette (8 colours, cycles).
const std::string& plotColor(std::size_t index);
/// Colour index % 8, dash pattern (index / 8) % 5: distinct for 40 indices.
SeriesStyle seriesStyle(std::size_t index);
/// A tick label: compact ("1e12", "2.5k", "0.25", "3e-4"), at most 7 characters.
std::string compactNumber(double value, double step);

/// The run's configurations in first-seen order: a solver's index picks its colour, a setting's
/// index among its solver's settings its dash pattern.
class FigureStyles {
 public:
  void add(const std::string& solver, const std::string& params);
  std::size_t solverIndex(const std::string& solver) const;
  std::size_t settingIndex(const std::string& solver, const std::string& params) const;

 private:
  std::map<std::string, std::size_t> solvers_;
  std::map<std::pair<std::string, std::string>, std::size_t> settings_;
  std::map<std::string, std::size_t> settings_per_solver_;
};
/// The styles of every row of a run (the same for every figure of its report).
FigureStyles figureStylesOf(const std::vector<ResultRow>& rows);

struct LabelledPath {
  std::string label;
  Path path;
  std::string solver;  // style key; empty: the label
  std::string params;
};

/// One series' style and, for the figure's legend, the entries in order: a line entry per series
/// or one ramp entry per ramped solver.
struct LegendItem {
  std::string label;
  SeriesStyle style;
  std::vector<std::string> ramp;  // non-empty: a colour bar
};
struct StyledSeries {
  std::vector<SeriesStyle> styles;  // per series
  std::vector<LegendItem> legend;
  std::vector<bool> ramped;  // per series: drawn in a ramp (thinner)
};
/// Assigns styles to a figure's series (see the file comment); `styles` null: from the series.
/// Without `ramps`, every series keeps its own style and legend entry (figures whose series are
/// compared one by one: performance profiles, box plots).
StyledSeries styleSeries(const std::vector<LabelledPath>& series, const FigureStyles* styles,
                         bool ramps = true);

/// Optional detail of the path figures (`--figure-details polygons,combs`).
struct FigureDetails {
  bool polygons = false;  // Bézier control polygons (dashed) with their control points
  bool combs = false;     // curvature combs
};

/// A pose to mark: position and heading (an empty or zero heading: no arrow).
struct FigurePose {
  enum class Kind { kStart, kGoal, kWaypoint };
  Kind kind = Kind::kStart;
  Point position;
  Point heading;
};

struct PathsFigureOptions {
  FigureDetails details;
  const FigureStyles* styles = nullptr;
  std::vector<FigurePose> poses;
  std::vector<Obstacle> obstacles;
  Path planned;  // a planned polyline (drawn grey, dashed, with its vertices)
};

/// Rows of several trials (planned with different seeds) keep only the first trial's; returns the
/// title's note (" (trial T of N)"), "" when the rows are of one trial or none.
std::string keepFirstTrial(std::vector<const ResultRow*>& rows);

/// Start and goal as the paths met them (from the measured row with the smallest start,
/// respectively goal, pose error), and the planned polyline's interior vertices as waypoints.
std::vector<FigurePose> scenarioPoses(const std::vector<const ResultRow*>& rows);

/// Plane a paths figure shows: xy (2D paths, the plan view of 3D ones) or xz (the side view of 3D
/// paths; needs every path to be 3D).
enum class PathProjection { kXY, kXZ };
std::string pathsFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                        PathProjection projection = PathProjection::kXY,
                        const PathsFigureOptions& options = {});
/// The title suffix naming what a paths figure shows beside the paths.
std::string pathsFigureContents(const FigureDetails& details);
std::string curvatureProfileFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                                   const FigureStyles* styles = nullptr);
/// Whether curvatureProfileFigure draws these per-series peaks on a log axis (their ratio > 100).
bool curvatureAxisIsLog(const std::vector<double>& peaks);

struct TradeoffPoint {
  std::string label;
  double max_curvature = 0.0;
  double length = 0.0;
  std::string solver;  // its colour with FigureStyles (empty: the next palette colour)
};
/// A named line of points drawn in κmax order (the caller's order does not matter).
struct TradeoffSeries {
  std::string label;
  std::vector<TradeoffPoint> points;
  std::string solver;
};
/// sweep: the composite points in sweep order (joined by a line); others: single markers;
/// series: dashed lines through their points sorted by max curvature (ties by length). Points of
/// a series beyond the figure's off-scale limit (3 × the sweep's largest κmax) are left out of
/// its line, and its legend entry says how many. With `styles`, a point or series of a solver has
/// the solver's colour (the sweep: the first point's solver); markers differ in shape.
std::string tradeoffFigure(const std::string& title, const std::vector<TradeoffPoint>& sweep,
                           const std::vector<TradeoffPoint>& others,
                           const std::vector<TradeoffSeries>& series = {},
                           const FigureStyles* styles = nullptr);

/// Samples of a path: position (x and the coordinate `vertical_axis`: 1 = y, 2 = z of a 3D path),
/// arc length from the start, curvature and unit normal in that plane, `per_segment` + 1 samples
/// per segment.
struct PathSample {
  PlotPoint position;
  double arc_length = 0.0;
  double curvature = 0.0;
  PlotPoint normal;  // unit, towards the centre of curvature in the xy projection (zero if none)
};
std::vector<PathSample> samplePath(const Path& path, int per_segment, int vertical_axis = 1);

}  // namespace smoothbench
