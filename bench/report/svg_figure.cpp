#include "bench/report/svg_figure.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace smoothbench {
namespace {

constexpr double kSvgWidth = 900;
constexpr double kSvgHeight = 500;

std::string num(double value) {
  if (std::abs(value) < 0.005) value = 0.0;  // no "-0.00"
  return fmt::format("{:.2f}", value);
}

double niceStep(double range) {
  if (!(range > 0) || !std::isfinite(range)) return 1.0;
  const double raw = range / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0, 10.0}) {
    if (factor * magnitude >= raw) return factor * magnitude;
  }
  return 10.0 * magnitude;
}

std::string tickLabel(double value, double step) {
  if (std::abs(value) < step * 1e-9) value = 0.0;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", value, decimals);
}

std::string markerElement(PlotPoint p, const std::string& color, const std::string& shape) {
  const double r = 5;
  if (shape == "square") {
    return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>",
                       num(p.x - r), num(p.y - r), num(2 * r), num(2 * r), color);
  }
  if (shape == "triangle") {
    return fmt::format("<polygon points=\"{},{} {},{} {},{}\" fill=\"{}\"/>", num(p.x),
                       num(p.y - r - 1), num(p.x - r - 1), num(p.y + r), num(p.x + r + 1),
                       num(p.y + r), color);
  }
  if (shape == "diamond") {
    return fmt::format("<polygon points=\"{},{} {},{} {},{} {},{}\" fill=\"{}\"/>", num(p.x),
                       num(p.y - r - 1), num(p.x + r + 1), num(p.y), num(p.x), num(p.y + r + 1),
                       num(p.x - r - 1), num(p.y), color);
  }
  return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>", num(p.x), num(p.y),
                     num(r - 1), color);
}

struct Range {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    min = std::min(min, v);
    max = std::max(max, v);
  }
  bool valid() const { return min <= max; }
};

// Pads a range by a fraction and makes it non-degenerate.
void padded(Range& r, double fraction) {
  if (!r.valid()) r.min = 0, r.max = 1;
  double span = r.max - r.min;
  if (span <= 1e-12 * std::max(1.0, std::abs(r.max))) span = std::max(1.0, std::abs(r.max));
  r.min -= fraction * span;
  r.max += fraction * span;
}

}  // namespace

std::string escapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const std::string& plotColor(std::size_t index) {
  static const std::vector<std::string> palette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                   "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                                   "#7f7f7f", "#bcbd22"};
  return palette[index % palette.size()];
}

SvgFigure::SvgFigure(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void SvgFigure::setBounds(double x_min, double x_max, double y_min, double y_max,
                          bool equal_aspect) {
  x_min_ = x_min, x_max_ = x_max, y_min_ = y_min, y_max_ = y_max;
  if (equal_aspect) {
    const double scale = std::max((x_max - x_min) / plot_width_, (y_max - y_min) / plot_height_);
    const double x_mid = 0.5 * (x_min + x_max), y_mid = 0.5 * (y_min + y_max);
    x_min_ = x_mid - 0.5 * scale * plot_width_;
    x_max_ = x_mid + 0.5 * scale * plot_width_;
    y_min_ = y_mid - 0.5 * scale * plot_height_;
    y_max_ = y_mid + 0.5 * scale * plot_height_;
  }
}

double SvgFigure::px(double x) const {
  return plot_left_ + (x - x_min_) / (x_max_ - x_min_) * plot_width_;
}
double SvgFigure::py(double y) const {
  return plot_top_ + (y_max_ - y) / (y_max_ - y_min_) * plot_height_;
}

void SvgFigure::addPolyline(const std::vector<PlotPoint>& points, const std::string& color,
                            double width, bool dashed, double opacity) {
  if (points.empty()) return;
  std::string coords;
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!coords.empty()) coords += ' ';
    coords += fmt::format("{},{}", num(px(p.x)), num(py(p.y)));
  }
  body_.push_back(fmt::format(
      "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{}{}/>", coords,
      color, num(width), dashed ? " stroke-dasharray=\"5,4\"" : "",
      opacity < 1.0 ? fmt::format(" stroke-opacity=\"{}\"", num(opacity)) : std::string()));
}

void SvgFigure::addSegments(const std::vector<std::pair<PlotPoint, PlotPoint>>& lines,
                            const std::string& color, double width, double opacity) {
  if (lines.empty()) return;
  std::string d;
  for (const auto& [a, b] : lines) {
    if (!d.empty()) d += ' ';
    d += fmt::format("M{},{}L{},{}", num(px(a.x)), num(py(a.y)), num(px(b.x)), num(py(b.y)));
  }
  body_.push_back(fmt::format(
      "<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-opacity=\"{}\"/>", d,
      color, num(width), num(opacity)));
}

void SvgFigure::addMarker(PlotPoint point, const std::string& color, const std::string& shape) {
  body_.push_back(markerElement({px(point.x), py(point.y)}, color, shape));
}

void SvgFigure::addText(PlotPoint point, const std::string& text, const std::string& anchor) {
  labels_.push_back(fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"{}\">{}</text>",
                                num(px(point.x)), num(py(point.y)), anchor, escapeXml(text)));
}

void SvgFigure::addLegendEntry(const std::string& label, const std::string& color, bool marker,
                               const std::string& shape) {
  legend_.push_back({label, color, shape, marker});
}

std::string SvgFigure::render() const {
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      kSvgWidth, kSvgHeight);
  out += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"white\"/>\n", kSvgWidth, kSvgHeight);
  out += fmt::format("<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
                     num(plot_left_ + plot_width_ / 2), escapeXml(title_));
  // Grid and ticks.
  const double x_step = niceStep(x_max_ - x_min_), y_step = niceStep(y_max_ - y_min_);
  for (double x = std::ceil(x_min_ / x_step) * x_step; x <= x_max_ + 1e-9 * x_step; x += x_step) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e0e0e0\"/>"
        "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
        num(px(x)), num(plot_top_), num(plot_top_ + plot_height_),
        num(plot_top_ + plot_height_ + 16), tickLabel(x, x_step));
  }
  for (double y = std::ceil(y_min_ / y_step) * y_step; y <= y_max_ + 1e-9 * y_step; y += y_step) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#e0e0e0\"/>"
        "<text x=\"{3}\" y=\"{4}\" text-anchor=\"end\">{5}</text>\n",
        num(plot_left_), num(py(y)), num(plot_left_ + plot_width_), num(plot_left_ - 6),
        num(py(y) + 4), tickLabel(y, y_step));
  }
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n",
      num(plot_left_), num(plot_top_), num(plot_width_), num(plot_height_));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                     num(plot_left_ + plot_width_ / 2), num(plot_top_ + plot_height_ + 36),
                     escapeXml(x_label_));
  out += fmt::format(
      "<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0})\">{1}"
      "</text>\n",
      num(plot_top_ + plot_height_ / 2), escapeXml(y_label_));
  // Data, clipped to the plot area.
  out += fmt::format(
      "<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
      num(plot_left_), num(plot_top_), num(plot_width_), num(plot_height_));
  out += "<g clip-path=\"url(#plot)\">\n";
  for (const auto& element : body_) out += element + "\n";
  out += "</g>\n";
  for (const auto& element : labels_) out += element + "\n";
  // Legend to the right of the plot.
  const double legend_x = plot_left_ + plot_width_ + 12;
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const auto& entry = legend_[i];
    const double y = plot_top_ + 10 + 18.0 * static_cast<double>(i);
    if (entry.marker) {
      out += markerElement({legend_x + 10, y}, entry.color, entry.shape);
    } else {
      out += fmt::format(
          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2.5\"/>",
          num(legend_x), num(y), num(legend_x + 20), num(y), entry.color);
    }
    std::string label = entry.label;
    if (label.size() > 40) label = label.substr(0, 39) + "…";
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(legend_x + 26), num(y + 4),
                       escapeXml(label));
  }
  out += "</svg>\n";
  return out;
}

std::vector<PathSample> samplePath(const Path& path, int per_segment, int vertical_axis) {
  const int v = vertical_axis;
  std::vector<PathSample> samples;
  double arc_length = 0.0;
  Point previous;
  for (const auto& segment : path.segments) {
    for (int i = 0; i <= per_segment; ++i) {
      const double s = static_cast<double>(i) / per_segment;
      const Point point = segmentPoint(segment, s);
      if (previous.size() == point.size()) arc_length += (point - previous).norm();
      previous = point;
      PathSample sample;
      sample.position = {point[0], point[v]};
      sample.arc_length = arc_length;
      sample.curvature = segmentCurvature(segment, s);
      // Normal in the xy projection, turned towards the side the tangent turns to.
      const double h = 1e-4;
      const Point t0 = segmentUnitTangent(segment, std::max(0.0, s - h));
      const Point t1 = segmentUnitTangent(segment, std::min(1.0, s + h));
      const Point t = segmentUnitTangent(segment, s);
      const double turn = t0[0] * t1[v] - t0[v] * t1[0];
      const double planar = std::hypot(t[0], t[v]);
      if (planar > 1e-12) {
        const double sign = turn < 0 ? -1.0 : 1.0;
        sample.normal = {-sign * t[v] / planar, sign * t[0] / planar};
      }
      samples.push_back(sample);
    }
  }
  return samples;
}

std::string pathsFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                        PathProjection projection) {
  const bool projected =
      std::any_of(paths.begin(), paths.end(), [](const auto& p) { return p.path.dim == 3; });
  const bool xz = projection == PathProjection::kXZ;
  const int v = xz ? 2 : 1;
  SvgFigure figure(title + (projected ? (xz ? " (xz projection)" : " (xy projection)") : ""),
                   "x (m)", xz ? "z (m)" : "y (m)");
  Range xr, yr;
  double max_curvature = 0.0;
  std::vector<std::vector<PathSample>> all_samples;
  for (const auto& labelled : paths) {
    all_samples.push_back(samplePath(labelled.path, 120, v));
    for (const auto& s : all_samples.back()) {
      xr.add(s.position.x);
      yr.add(s.position.y);
      if (std::isfinite(s.curvature)) max_curvature = std::max(max_curvature, s.curvature);
    }
    for (const auto& segment : labelled.path.segments) {
      if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
        const auto& cp = bezier->curve.controlPoints();
        for (Eigen::Index i = 0; i < cp.rows(); ++i) xr.add(cp(i, 0)), yr.add(cp(i, v));
      }
    }
  }
  padded(xr, 0.08);
  padded(yr, 0.08);
  figure.setBounds(xr.min, xr.max, yr.min, yr.max, true);
  // Comb teeth at most 15% of the larger extent.
  const double extent = std::max(xr.max - xr.min, yr.max - yr.min);
  const double comb_scale = max_curvature > 0 ? 0.15 * extent / max_curvature : 0.0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string& color = plotColor(k);
    const auto& samples = all_samples[k];
    std::vector<std::pair<PlotPoint, PlotPoint>> teeth;
    std::vector<PlotPoint> comb_outline;
    for (std::size_t i = 0; i < samples.size(); i += 3) {
      const auto& s = samples[i];
      const double len = std::isfinite(s.curvature) ? s.curvature * comb_scale : 0.0;
      const PlotPoint tip{s.position.x - len * s.normal.x, s.position.y - len * s.normal.y};
      teeth.push_back({s.position, tip});
      comb_outline.push_back(tip);
    }
    figure.addSegments(teeth, color, 0.6, 0.45);
    figure.addPolyline(comb_outline, color, 0.8, false, 0.6);
    for (const auto& segment : paths[k].path.segments) {
      if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
        std::vector<PlotPoint> polygon;
        const auto& cp = bezier->curve.controlPoints();
        for (Eigen::Index i = 0; i < cp.rows(); ++i) polygon.push_back({cp(i, 0), cp(i, v)});
        figure.addPolyline(polygon, color, 1.0, true, 0.8);
        for (const auto& p : polygon) figure.addMarker(p, color, "square");
      }
    }
    std::vector<PlotPoint> line;
    for (const auto& s : samples) line.push_back(s.position);
    figure.addPolyline(line, color, 2.2, false);
    figure.addLegendEntry(paths[k].label, color, false);
  }
  return figure.render();
}

std::string curvatureProfileFigure(const std::string& title,
                                   const std::vector<LabelledPath>& paths) {
  SvgFigure figure(title, "arc length s (m)", "curvature κ (1/m)");
  Range xr, yr;
  yr.add(0.0);
  std::vector<std::vector<PathSample>> all_samples;
  for (const auto& labelled : paths) {
    all_samples.push_back(samplePath(labelled.path, 200));
    for (const auto& s : all_samples.back()) xr.add(s.arc_length), yr.add(s.curvature);
  }
  padded(xr, 0.02);
  if (!yr.valid() || yr.max <= 0) yr.max = 1.0;
  yr.max *= 1.08;
  figure.setBounds(xr.min, xr.max, 0.0, yr.max, false);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    std::vector<PlotPoint> line;
    for (const auto& s : all_samples[k]) line.push_back({s.arc_length, s.curvature});
    figure.addPolyline(line, plotColor(k), 2.0, false);
    figure.addLegendEntry(paths[k].label, plotColor(k), false);
  }
  return figure.render();
}

std::string tradeoffFigure(const std::string& title, const std::vector<TradeoffPoint>& sweep,
                           const std::vector<TradeoffPoint>& others,
                           const std::vector<TradeoffSeries>& series) {
  SvgFigure figure(title, "max curvature κmax (1/m)", "length L (m)");
  Range xr, yr;
  for (const auto& p : sweep) xr.add(p.max_curvature), yr.add(p.length);
  // A baseline far beyond the sweep (e.g. exact-length's kinked curve) would squash the sweep to
  // a line: such points are drawn at the right edge and their legend gives the value.
  const double off_scale = xr.valid() ? 3.0 * xr.max : std::numeric_limits<double>::infinity();
  std::vector<TradeoffPoint> shown = others;
  for (auto& p : shown) {
    if (p.max_curvature > off_scale) {
      p.label += fmt::format(" (κmax {:.3g}, off scale)", p.max_curvature);
      p.max_curvature = off_scale;
    }
    xr.add(p.max_curvature), yr.add(p.length);
  }
  std::vector<std::vector<PlotPoint>> lines;
  std::vector<std::size_t> left_out;
  for (const auto& s : series) {
    std::vector<TradeoffPoint> points = s.points;
    std::sort(points.begin(), points.end(), [](const TradeoffPoint& a, const TradeoffPoint& b) {
      return std::tie(a.max_curvature, a.length) < std::tie(b.max_curvature, b.length);
    });
    lines.emplace_back();
    left_out.push_back(0);
    for (const auto& p : points) {
      if (!std::isfinite(p.max_curvature) || !std::isfinite(p.length) ||
          p.max_curvature > off_scale) {
        ++left_out.back();
        continue;
      }
      lines.back().push_back({p.max_curvature, p.length});
      xr.add(p.max_curvature), yr.add(p.length);
    }
  }
  padded(xr, 0.06);
  padded(yr, 0.06);
  figure.setBounds(xr.min, xr.max, yr.min, yr.max, false);
  std::vector<PlotPoint> line;
  for (const auto& p : sweep) line.push_back({p.max_curvature, p.length});
  figure.addPolyline(line, plotColor(0), 1.5, false);
  for (const auto& p : line) figure.addMarker(p, plotColor(0), "circle");
  if (!sweep.empty()) {
    figure.addLegendEntry("composite sweep", plotColor(0), true, "circle");
  }
  static const char* shapes[] = {"square", "triangle", "diamond"};
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const std::string& color = plotColor(k + 1);
    figure.addMarker({shown[k].max_curvature, shown[k].length}, color, shapes[k % 3]);
    figure.addLegendEntry(shown[k].label, color, true, shapes[k % 3]);
  }
  for (std::size_t j = 0; j < series.size(); ++j) {
    const std::string& color = plotColor(shown.size() + 1 + j);
    figure.addPolyline(lines[j], color, 1.5, true);
    for (const auto& p : lines[j]) figure.addMarker(p, color, "diamond");
    std::string label = series[j].label;
    if (left_out[j] > 0) {
      label += fmt::format(" ({} point{} beyond κmax {:.3g} not drawn)", left_out[j],
                           left_out[j] == 1 ? "" : "s", off_scale);
    }
    figure.addLegendEntry(label, color, true, "diamond");
  }
  return figure.render();
}

}  // namespace smoothbench
