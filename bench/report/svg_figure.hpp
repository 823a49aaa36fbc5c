// A small SVG writer for the report's figures (no external plotting library): a plot area with
// axes, ticks, polylines, markers and a legend, mapped from data coordinates. Output is
// deterministic: coordinates are printed with 2 decimals, in insertion order.
//
// Figures built on it:
//  - pathsFigure: paths overlaid in the xy plane (3D paths projected onto xy, or onto xz), each
//  Bézier
//    segment's control polygon (dashed) and a curvature comb (normals scaled by κ).
//  - curvatureProfileFigure: κ(s) against arc length s, one line per path.
//  - tradeoffFigure: length against max curvature for a weight sweep (a line through the sweep
//    points) with other solvers as single points and series (e.g. the length–curvature frontier
//    traced by a sweep of the bound K) as dashed lines.
#pragma once

#include <string>
#include <vector>

#include "solvers/path.hpp"

namespace smoothbench {

struct PlotPoint {
  double x = 0.0;
  double y = 0.0;
};

class SvgFigure {
 public:
  SvgFigure(std::string title, std::string x_label, std::string y_label);

  /// Data range shown; when equal_aspect, one data unit has the same length on both axes.
  void setBounds(double x_min, double x_max, double y_min, double y_max, bool equal_aspect);
  void addPolyline(const std::vector<PlotPoint>& points, const std::string& color, double width,
                   bool dashed, double opacity = 1.0);
  /// Separate short lines (e.g. comb teeth), drawn as one path element.
  void addSegments(const std::vector<std::pair<PlotPoint, PlotPoint>>& lines,
                   const std::string& color, double width, double opacity);
  /// shape: "circle", "square", "triangle" or "diamond".
  void addMarker(PlotPoint point, const std::string& color, const std::string& shape);
  void addLegendEntry(const std::string& label, const std::string& color, bool marker,
                      const std::string& shape = "circle");
  /// A text label at a data point; anchor "start", "middle" or "end"; drawn unclipped.
  void addText(PlotPoint point, const std::string& text, const std::string& anchor = "middle");

  std::string render() const;

 private:
  struct Legend {
    std::string label, color, shape;
    bool marker;
  };
  double px(double x) const;
  double py(double y) const;
  std::string title_, x_label_, y_label_;
  double x_min_ = 0, x_max_ = 1, y_min_ = 0, y_max_ = 1;
  double plot_left_ = 70, plot_top_ = 40, plot_width_ = 520, plot_height_ = 400;
  std::vector<std::string> body_;    // elements in data coordinates already mapped
  std::vector<std::string> labels_;  // text elements, drawn over the plot, unclipped
  std::vector<Legend> legend_;
};

/// Escapes &, <, >, " for SVG text and attributes.
std::string escapeXml(const std::string& text);

/// The nth colour of a fixed palette (cycles).
const std::string& plotColor(std::size_t index);

struct LabelledPath {
  std::string label;
  Path path;
};

/// Plane a paths figure shows: xy (2D paths, the plan view of 3D ones) or xz (the side view of 3D
/// paths; needs every path to be 3D).
enum class PathProjection { kXY, kXZ };
std::string pathsFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                        PathProjection projection = PathProjection::kXY);
std::string curvatureProfileFigure(const std::string& title,
                                   const std::vector<LabelledPath>& paths);

struct TradeoffPoint {
  std::string label;
  double max_curvature = 0.0;
  double length = 0.0;
};
/// A named line of points drawn in κmax order (the caller's order does not matter).
struct TradeoffSeries {
  std::string label;
  std::vector<TradeoffPoint> points;
};
/// sweep: the composite points in sweep order (joined by a line); others: single markers;
/// series: dashed lines through their points sorted by max curvature (ties by length). Points of
/// a series beyond the figure's off-scale limit (3 × the sweep's largest κmax) are left out of
/// its line, and its legend entry says how many.
std::string tradeoffFigure(const std::string& title, const std::vector<TradeoffPoint>& sweep,
                           const std::vector<TradeoffPoint>& others,
                           const std::vector<TradeoffSeries>& series = {});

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
