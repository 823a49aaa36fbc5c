#include "bench/report/svg_figure.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "bench/results/results.hpp"

namespace smoothbench {
namespace {

constexpr double kSvgWidth = 900;
constexpr double kSvgHeight = 500;
constexpr double kLegendRow = 18;
constexpr double kCharWidth = 6.8;  // a generous average for 12 px sans-serif
constexpr std::size_t kLegendChars = 60;
const char* const kDashes[] = {"", "8,4", "2,3", "9,3,2,3", "14,4"};
const std::string kPoseColor = "#000000";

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

// Code points of UTF-8 text.
std::size_t textLength(const std::string& text) {
  std::size_t n = 0;
  for (unsigned char c : text) n += (c & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

// The first `chars` code points, with "…" when shortened.
std::string shortened(const std::string& text, std::size_t chars) {
  if (textLength(text) <= chars) return text;
  std::size_t n = 0, i = 0;
  for (; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 && n++ == chars - 1) break;
  }
  return text.substr(0, i) + "…";
}

std::string dashAttribute(const std::string& dash) {
  return dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", dash);
}

std::string markerElement(PlotPoint p, const std::string& color, const std::string& shape,
                          bool filled = true, double r = 5) {
  const std::string paint =
      filled ? fmt::format("fill=\"{}\"", color)
             : fmt::format("fill=\"white\" stroke=\"{}\" stroke-width=\"1.8\"", color);
  if (shape == "square") {
    return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" {}/>", num(p.x - r),
                       num(p.y - r), num(2 * r), num(2 * r), paint);
  }
  if (shape == "triangle") {
    return fmt::format("<polygon points=\"{},{} {},{} {},{}\" {}/>", num(p.x), num(p.y - r - 1),
                       num(p.x - r - 1), num(p.y + r), num(p.x + r + 1), num(p.y + r), paint);
  }
  if (shape == "diamond") {
    return fmt::format("<polygon points=\"{},{} {},{} {},{} {},{}\" {}/>", num(p.x),
                       num(p.y - r - 1), num(p.x + r + 1), num(p.y), num(p.x), num(p.y + r + 1),
                       num(p.x - r - 1), num(p.y), paint);
  }
  return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" {}/>", num(p.x), num(p.y), num(r - 1),
                     paint);
}

// "#rrggbb" mixed with `other` (t = 0: colour, 1: other).
std::string mixColor(const std::string& color, const std::string& other, double t) {
  const auto channel = [](const std::string& c, int i) {
    return std::stoi(c.substr(1 + 2 * i, 2), nullptr, 16);
  };
  std::string out = "#";
  for (int i = 0; i < 3; ++i) {
    const double v = (1 - t) * channel(color, i) + t * channel(other, i);
    out += fmt::format("{:02x}", std::clamp(static_cast<int>(std::lround(v)), 0, 255));
  }
  return out;
}

// The numeric value of `key` in "a=1;b=2" params, if any.
std::optional<double> paramNumber(const std::string& params, const std::string& key) {
  std::size_t pos = 0;
  while (pos <= params.size()) {
    const std::size_t end = std::min(params.find(';', pos), params.size());
    const std::string item = params.substr(pos, end - pos);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos && item.substr(0, eq) == key) {
      try {
        std::size_t used = 0;
        const double v = std::stod(item.substr(eq + 1), &used);
        if (used == item.size() - eq - 1) return v;
      } catch (const std::exception&) {
      }
      return std::nullopt;
    }
    pos = end + 1;
  }
  return std::nullopt;
}

std::vector<std::string> paramKeys(const std::string& params) {
  std::vector<std::string> keys;
  std::size_t pos = 0;
  while (pos < params.size()) {
    const std::size_t end = std::min(params.find(';', pos), params.size());
    const std::string item = params.substr(pos, end - pos);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) keys.push_back(item.substr(0, eq));
    pos = end + 1;
  }
  return keys;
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
  // Okabe & Ito (2008), ordered so that the first ones are the most distinct on white.
  // Sky blue comes late: a ramp of it would look like one of blue.
  static const std::vector<std::string> palette = {"#0072b2", "#d55e00", "#009e73", "#e69f00",
                                                   "#cc79a7", "#000000", "#56b4e9", "#f0e442"};
  return palette[index % palette.size()];
}

SeriesStyle seriesStyle(std::size_t index) {
  return {plotColor(index), kDashes[(index / 8) % std::size(kDashes)]};
}

std::string compactNumber(double value, double step) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
  if (!(step > 0) || !std::isfinite(step)) step = std::abs(value) > 0 ? std::abs(value) : 1.0;
  if (std::abs(value) < step * 1e-9) return "0";
  const double a = std::abs(value);
  // Decimals that tell `step`-apart values of magnitude `scale` apart, at most `most`.
  const auto decimals = [](double scaled_step, int most) {
    const int d = static_cast<int>(-std::floor(std::log10(scaled_step) + 1e-9));
    return std::clamp(d, 0, most);
  };
  const auto trimmed = [](std::string text) {
    if (text.find('.') == std::string::npos) return text;
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
  };
  if (a >= 1e6 || a < 1e-3) {
    int exponent = static_cast<int>(std::floor(std::log10(a)));
    double mantissa = value / std::pow(10.0, exponent);
    std::string m =
        trimmed(fmt::format("{:.{}f}", mantissa, decimals(step / std::pow(10.0, exponent), 1)));
    if (m == "10" || m == "-10") {
      ++exponent;
      m = value < 0 ? "-1" : "1";
    }
    return fmt::format("{}e{}", m, exponent);
  }
  if (a >= 1e3 && step >= 100) {
    return trimmed(fmt::format("{:.{}f}", value / 1e3, decimals(step / 1e3, 1))) + "k";
  }
  return trimmed(fmt::format("{:.{}f}", value, decimals(step, 4)));
}

void FigureStyles::add(const std::string& solver, const std::string& params) {
  solvers_.emplace(solver, solvers_.size());
  if (settings_.emplace(std::pair(solver, params), settings_per_solver_[solver]).second) {
    ++settings_per_solver_[solver];
  }
}

std::size_t FigureStyles::solverIndex(const std::string& solver) const {
  const auto it = solvers_.find(solver);
  return it == solvers_.end() ? solvers_.size() : it->second;
}

std::size_t FigureStyles::settingIndex(const std::string& solver, const std::string& params) const {
  const auto it = settings_.find({solver, params});
  return it == settings_.end() ? 0 : it->second;
}

FigureStyles figureStylesOf(const std::vector<ResultRow>& rows) {
  FigureStyles styles;
  for (const ResultRow& row : rows) styles.add(row.solver, row.params);
  return styles;
}

namespace {

// Draws styled series and their legend: ramps (thin) first, the later series' under the earlier
// ones (the run's first solver, often the subject, on top); then the single configurations over
// them. `point` maps a sample to its plotted point.
template <class Samples, class Point>
void drawStyledSeries(SvgFigure& figure, const StyledSeries& styled,
                      const std::vector<Samples>& samples, Point point, double ramp_width,
                      double single_width) {
  for (const bool ramp_pass : {true, false}) {
    for (std::size_t n = 0; n < samples.size(); ++n) {
      const std::size_t k = ramp_pass ? samples.size() - 1 - n : n;
      if (styled.ramped[k] != ramp_pass) continue;
      std::vector<PlotPoint> line;
      for (const auto& s : samples[k]) line.push_back(point(s));
      figure.addStyledPolyline(line, styled.styles[k], ramp_pass ? ramp_width : single_width);
    }
  }
  for (const auto& item : styled.legend) {
    if (item.ramp.empty()) {
      figure.addLegendLine(item.label, item.style);
    } else {
      figure.addLegendRamp(item.label, item.ramp);
    }
  }
}

}  // namespace

StyledSeries styleSeries(const std::vector<LabelledPath>& series, const FigureStyles* styles,
                         bool ramps) {
  FigureStyles own;
  const auto key = [](const LabelledPath& p) { return p.solver.empty() ? p.label : p.solver; };
  if (!styles) {
    for (const auto& p : series) own.add(key(p), p.params);
    styles = &own;
  }
  StyledSeries out;
  out.styles.resize(series.size());
  out.ramped.assign(series.size(), false);
  // Solvers with four or more settings in this figure: ramps.
  std::map<std::string, std::vector<std::size_t>> by_solver;
  for (std::size_t i = 0; i < series.size(); ++i) by_solver[key(series[i])].push_back(i);
  std::map<std::string, LegendItem> ramp_items;
  std::vector<std::pair<std::string, std::string>> used;
  const auto taken = [&](const SeriesStyle& s) {
    return std::find(used.begin(), used.end(), std::pair(s.color, s.dash)) != used.end();
  };
  for (const auto& [solver, members] : by_solver) {
    std::vector<std::string> settings;
    for (std::size_t i : members) {
      if (std::find(settings.begin(), settings.end(), series[i].params) == settings.end()) {
        settings.push_back(series[i].params);
      }
    }
    if (!ramps || settings.size() < 4) continue;
    // Order by the first parameter that varies and is numeric everywhere, else by first use.
    std::string swept;
    for (const std::string& k : paramKeys(settings.front())) {
      bool numeric = true, varies = false;
      const auto first = paramNumber(settings.front(), k);
      for (const auto& s : settings) {
        const auto v = paramNumber(s, k);
        numeric = numeric && v.has_value();
        varies = varies || (v && first && *v != *first);
      }
      if (numeric && varies) {
        swept = k;
        break;
      }
    }
    std::vector<std::size_t> order(settings.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (!swept.empty()) {
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return *paramNumber(settings[x], swept) < *paramNumber(settings[y], swept);
      });
    }
    const std::string& base = plotColor(styles->solverIndex(solver));
    const std::string dash = kDashes[(styles->solverIndex(solver) / 8) % std::size(kDashes)];
    // Dark (the colour mixed 45% with black) to light (mixed 75% with white), evenly.
    const std::string dark = mixColor(base, "#000000", 0.45);
    const std::string light = mixColor(base, "#ffffff", 0.75);
    const auto ramp = [&](double t) { return mixColor(dark, light, t); };
    std::map<std::string, std::string> color_of;
    LegendItem item;
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      const double t = order.size() > 1 ? static_cast<double>(rank) / (order.size() - 1) : 0.0;
      color_of[settings[order[rank]]] = ramp(t);
    }
    for (std::size_t k = 0; k < 9; ++k) {
      const double t = k / 8.0;
      item.ramp.push_back(ramp(t));
    }
    if (!swept.empty()) {
      item.label = fmt::format("{} ×{}: {} {} → {} (dark → light)", solver, settings.size(), swept,
                               compactNumber(*paramNumber(settings[order.front()], swept), 1e-4),
                               compactNumber(*paramNumber(settings[order.back()], swept), 1e-4));
    } else {
      item.label = fmt::format("{} ×{} settings (dark → light)", solver, settings.size());
    }
    item.style = {base, dash};
    for (std::size_t i : members) {
      SeriesStyle style{color_of[series[i].params], dash};
      for (std::size_t k = 0; taken(style) && k < std::size(kDashes); ++k) {
        style.dash = kDashes[k];
      }
      out.styles[i] = style;
      out.ramped[i] = true;
      used.emplace_back(style.color, style.dash);
    }
    ramp_items[solver] = item;
  }
  std::map<std::string, bool> ramp_listed;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string solver = key(series[i]);
    if (out.ramped[i]) {
      if (!ramp_listed[solver]) out.legend.push_back(ramp_items[solver]);
      ramp_listed[solver] = true;
      continue;
    }
    const std::size_t s = styles->solverIndex(solver);
    const std::size_t preferred =
        s % 8 + 8 * (s / 8 + styles->settingIndex(solver, series[i].params));
    SeriesStyle style = seriesStyle(preferred);
    for (std::size_t k = 1; taken(style) && k < 8 * std::size(kDashes); ++k) {
      style = seriesStyle(preferred + 8 * k);  // same colour, next dash; then the next colours
      if (k >= std::size(kDashes)) style = seriesStyle(preferred + k);
    }
    out.styles[i] = style;
    used.emplace_back(style.color, style.dash);
    out.legend.push_back({series[i].label, style, {}});
  }
  return out;
}

SvgFigure::SvgFigure(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

void SvgFigure::setBounds(double x_min, double x_max, double y_min, double y_max,
                          bool equal_aspect) {
  if (log_y_) {
    // Non-positive or non-finite bounds would make the decades' loop undefined: a sane range.
    if (!(y_max > 0) || !std::isfinite(y_max)) y_max = 1.0;
    if (!(y_min > 0) || !(y_min < y_max)) y_min = y_max / 10.0;
    y_min = std::log10(y_min);
    y_max = std::log10(y_max);
  }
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
  if (log_y_) y = y > 0 ? std::max(std::log10(y), y_min_) : y_min_;
  return plot_top_ + (y_max_ - y) / (y_max_ - y_min_) * plot_height_;
}

void SvgFigure::addPolyline(const std::vector<PlotPoint>& points, const std::string& color,
                            double width, bool dashed, double opacity) {
  addStyledPolyline(points, {color, dashed ? "5,4" : ""}, width, opacity);
}

void SvgFigure::addStyledPolyline(const std::vector<PlotPoint>& points, const SeriesStyle& style,
                                  double width, double opacity) {
  if (points.empty()) return;
  std::string coords;
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!coords.empty()) coords += ' ';
    coords += fmt::format("{},{}", num(px(p.x)), num(py(p.y)));
  }
  body_.push_back(fmt::format(
      "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{}{}/>", coords,
      style.color, num(width), dashAttribute(style.dash),
      opacity < 1.0 ? fmt::format(" stroke-opacity=\"{}\"", num(opacity)) : std::string()));
}

void SvgFigure::addFilledPolygon(const std::vector<PlotPoint>& points, const std::string& fill,
                                 double fill_opacity, const std::string& stroke) {
  if (points.empty()) return;
  std::string coords;
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (!coords.empty()) coords += ' ';
    coords += fmt::format("{},{}", num(px(p.x)), num(py(p.y)));
  }
  body_.push_back(
      fmt::format("<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"{}\" "
                  "stroke-width=\"1\"/>",
                  coords, fill, num(fill_opacity), stroke));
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

void SvgFigure::addPose(PlotPoint point, PlotPoint direction, const std::string& shape,
                        bool filled) {
  const PlotPoint p{px(point.x), py(point.y)};
  // The direction on the canvas (y down), unit.
  const double dx = direction.x * plot_width_ / (x_max_ - x_min_);
  const double dy = log_y_ ? 0.0 : -direction.y * plot_height_ / (y_max_ - y_min_);
  const double norm = std::hypot(dx, dy);
  std::string element = "<g class=\"pose\">";
  if (norm > 1e-12 && std::isfinite(norm)) {
    const double ux = dx / norm, uy = dy / norm, length = 26, head = 7;
    const PlotPoint tip{p.x + length * ux, p.y + length * uy};
    element += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"1.8\"/>",
        num(p.x), num(p.y), num(tip.x - head * ux), num(tip.y - head * uy), kPoseColor);
    element += fmt::format("<polygon points=\"{},{} {},{} {},{}\" fill=\"{}\"/>", num(tip.x),
                           num(tip.y), num(tip.x - head * ux - 0.5 * head * uy),
                           num(tip.y - head * uy + 0.5 * head * ux),
                           num(tip.x - head * ux + 0.5 * head * uy),
                           num(tip.y - head * uy - 0.5 * head * ux), kPoseColor);
  }
  element += markerElement(p, kPoseColor, shape, filled, shape == "diamond" ? 3.5 : 5) + "</g>";
  labels_.push_back(element);
}

void SvgFigure::addText(PlotPoint point, const std::string& text, const std::string& anchor) {
  labels_.push_back(fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"{}\">{}</text>",
                                num(px(point.x)), num(py(point.y)), anchor, escapeXml(text)));
}

void SvgFigure::addLegendEntry(const std::string& label, const std::string& color, bool marker,
                               const std::string& shape) {
  Legend entry;
  entry.label = label, entry.color = color, entry.shape = shape, entry.marker = marker;
  legend_.push_back(entry);
}

void SvgFigure::addLegendLine(const std::string& label, const SeriesStyle& style) {
  Legend entry;
  entry.label = label, entry.color = style.color, entry.dash = style.dash;
  legend_.push_back(entry);
}

void SvgFigure::addLegendRamp(const std::string& label, const std::vector<std::string>& colors) {
  Legend entry;
  entry.label = label, entry.ramp = colors;
  legend_.push_back(entry);
}

void SvgFigure::addLegendPose(const std::string& label, const std::string& shape, bool filled) {
  Legend entry;
  entry.label = label, entry.color = kPoseColor, entry.shape = shape, entry.pose = true;
  entry.filled = filled;
  legend_.push_back(entry);
}

FigureLayout SvgFigure::layout() const {
  FigureLayout out;
  out.canvas_height = kSvgHeight;
  out.legend_left = plot_left_ + plot_width_ + 12;
  out.legend_top = plot_top_;
  const std::size_t rows_per_column =
      static_cast<std::size_t>((kSvgHeight - plot_top_ - 10) / kLegendRow);
  std::size_t chars = 0;
  for (const auto& entry : legend_) {
    chars = std::max(chars, std::min(textLength(entry.label), kLegendChars + 1));
  }
  const double column_width = 26 + kCharWidth * static_cast<double>(chars) + 14;
  out.legend_columns = (legend_.size() + rows_per_column - 1) / rows_per_column;
  const std::size_t rows = std::min(legend_.size(), rows_per_column);
  out.legend_right = out.legend_left + column_width * static_cast<double>(out.legend_columns);
  out.legend_bottom = out.legend_top + kLegendRow * static_cast<double>(rows);
  out.canvas_width = std::max(kSvgWidth, std::ceil(out.legend_right + 8));
  return out;
}

std::string SvgFigure::render() const {
  const FigureLayout geometry = layout();
  const double width = geometry.canvas_width;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      width, kSvgHeight);
  out += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"white\"/>\n", width, kSvgHeight);
  {
    // The title over the plot, or centred on the canvas (smaller, then shortened) when longer.
    const double chars = static_cast<double>(textLength(title_));
    double size = 14, x = plot_left_ + plot_width_ / 2;
    std::string title = title_;
    if (chars * 0.56 * size > plot_width_ + 2 * plot_left_ - 20) x = width / 2;
    if (chars * 0.56 * size > width - 20) size = std::max(10.0, (width - 20) / (0.56 * chars));
    if (chars * 0.56 * size > width - 20) {
      title = shortened(title_, static_cast<std::size_t>((width - 20) / (0.56 * size)));
    }
    out +=
        fmt::format("<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"{}\">{}</text>\n",
                    num(x), num(size), escapeXml(title));
  }
  // Grid and ticks.
  const double x_step = niceStep(x_max_ - x_min_);
  for (double x = std::ceil(x_min_ / x_step) * x_step; x <= x_max_ + 1e-9 * x_step; x += x_step) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e0e0e0\"/>"
        "<text x=\"{0}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
        num(px(x)), num(plot_top_), num(plot_top_ + plot_height_),
        num(plot_top_ + plot_height_ + 16), compactNumber(x, x_step));
  }
  const auto y_tick = [&](double canvas_y, const std::string& label) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#e0e0e0\"/>"
        "<text x=\"{3}\" y=\"{4}\" text-anchor=\"end\">{5}</text>\n",
        num(plot_left_), num(canvas_y), num(plot_left_ + plot_width_), num(plot_left_ - 6),
        num(canvas_y + 4), label);
  };
  const auto canvas_y = [&](double axis_y) {
    return plot_top_ + (y_max_ - axis_y) / (y_max_ - y_min_) * plot_height_;
  };
  if (log_y_) {
    // Decades (every k-th when many), labelled 10^e compactly.
    const int first = static_cast<int>(std::ceil(y_min_ - 1e-9));
    const int last = static_cast<int>(std::floor(y_max_ + 1e-9));
    const int every = std::max(1, (last - first + 8) / 8);
    for (int e = first; e <= last; ++e) {
      if ((e - first) % every != 0) continue;
      const double value = std::pow(10.0, e);
      y_tick(canvas_y(e), compactNumber(value, value));
    }
  } else {
    const double y_step = niceStep(y_max_ - y_min_);
    for (double y = std::ceil(y_min_ / y_step) * y_step; y <= y_max_ + 1e-9 * y_step; y += y_step) {
      y_tick(canvas_y(y), compactNumber(y, y_step));
    }
  }
  out += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n",
      num(plot_left_), num(plot_top_), num(plot_width_), num(plot_height_));
  out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                     num(plot_left_ + plot_width_ / 2), num(plot_top_ + plot_height_ + 36),
                     escapeXml(x_label_));
  out += fmt::format(
      "<text x=\"14\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {0})\">{1}"
      "</text>\n",
      num(plot_top_ + plot_height_ / 2), escapeXml(shortened(y_label_, 64)));
  // Data, clipped to the plot area.
  out += fmt::format(
      "<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
      num(plot_left_), num(plot_top_), num(plot_width_), num(plot_height_));
  out += "<g clip-path=\"url(#plot)\">\n";
  for (const auto& element : body_) out += element + "\n";
  out += "</g>\n";
  for (const auto& element : labels_) out += element + "\n";
  // Legend to the right of the plot, in columns.
  const std::size_t rows_per_column =
      static_cast<std::size_t>((kSvgHeight - plot_top_ - 10) / kLegendRow);
  const double column_width =
      geometry.legend_columns > 0
          ? (geometry.legend_right - geometry.legend_left) / geometry.legend_columns
          : 0.0;
  out += "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < legend_.size(); ++i) {
    const auto& entry = legend_[i];
    const double legend_x =
        geometry.legend_left + column_width * static_cast<double>(i / rows_per_column);
    const double y =
        geometry.legend_top + 10 + kLegendRow * static_cast<double>(i % rows_per_column);
    if (entry.pose) {
      out += markerElement({legend_x + 10, y}, entry.color, entry.shape, entry.filled);
    } else if (entry.marker) {
      out += markerElement({legend_x + 10, y}, entry.color, entry.shape);
    } else if (!entry.ramp.empty()) {
      const double w = 20.0 / static_cast<double>(entry.ramp.size());
      for (std::size_t k = 0; k < entry.ramp.size(); ++k) {
        out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"8\" fill=\"{}\"/>",
                           num(legend_x + w * static_cast<double>(k)), num(y - 4), num(w + 0.3),
                           entry.ramp[k]);
      }
    } else {
      out += fmt::format(
          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2.5\"{}/>",
          num(legend_x), num(y), num(legend_x + 20), num(y), entry.color,
          dashAttribute(entry.dash));
    }
    out += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(legend_x + 26), num(y + 4),
                       escapeXml(shortened(entry.label, kLegendChars)));
  }
  out += "</g>\n</svg>\n";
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

std::string keepFirstTrial(std::vector<const ResultRow*>& rows) {
  std::set<int> trials;
  for (const ResultRow* row : rows) {
    if (row->trial) trials.insert(*row->trial);
  }
  if (trials.size() < 2) return "";
  const int first = *trials.begin();
  std::erase_if(rows, [first](const ResultRow* row) { return row->trial && *row->trial != first; });
  return fmt::format(" (trial {} of {})", first, trials.size());
}

std::vector<FigurePose> scenarioPoses(const std::vector<const ResultRow*>& rows) {
  std::vector<FigurePose> poses;
  const ResultRow* start = nullptr;
  const ResultRow* goal = nullptr;
  const auto score = [](const PathMetrics& m, bool at_start) {
    return at_start ? m.start_position_error + 1e-3 * m.start_heading_error_deg
                    : m.goal_position_error + 1e-3 * m.goal_heading_error_deg;
  };
  for (const ResultRow* row : rows) {
    if (!row->metrics || row->path.empty()) continue;
    if (!start || score(*row->metrics, true) < score(*start->metrics, true)) start = row;
    if (!goal || score(*row->metrics, false) < score(*goal->metrics, false)) goal = row;
  }
  if (start) {
    const Segment& first = start->path.segments.front();
    poses.push_back(
        {FigurePose::Kind::kStart, segmentPoint(first, 0.0), segmentUnitTangent(first, 0.0)});
  }
  if (goal) {
    const Segment& last = goal->path.segments.back();
    poses.push_back(
        {FigurePose::Kind::kGoal, segmentPoint(last, 1.0), segmentUnitTangent(last, 1.0)});
  }
  if (!rows.empty()) {
    const Path& planned = rows.front()->planned_path;
    for (std::size_t i = 0; i + 1 < planned.segments.size(); ++i) {
      poses.push_back({FigurePose::Kind::kWaypoint, segmentPoint(planned.segments[i], 1.0), {}});
    }
  }
  return poses;
}

std::string pathsFigureContents(const FigureDetails& details) {
  std::string out = "paths";
  if (details.polygons) out += ", control polygons (dashed)";
  if (details.combs) out += ", curvature combs";
  return out;
}

std::string pathsFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                        PathProjection projection, const PathsFigureOptions& options) {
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
    if (!options.details.polygons) continue;
    for (const auto& segment : labelled.path.segments) {
      if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
        const auto& cp = bezier->curve.controlPoints();
        for (Eigen::Index i = 0; i < cp.rows(); ++i) xr.add(cp(i, 0)), yr.add(cp(i, v));
      }
    }
  }
  const auto projected_point = [&](const Point& p) {
    return PlotPoint{p[0], p.size() > v ? p[v] : 0.0};
  };
  for (const auto& obstacle : options.obstacles) {
    if (obstacle.center.size() <= v) continue;
    const PlotPoint c = projected_point(obstacle.center);
    xr.add(c.x - obstacle.radius), xr.add(c.x + obstacle.radius);
    yr.add(c.y - obstacle.radius), yr.add(c.y + obstacle.radius);
  }
  const std::vector<PathSample> planned = samplePath(options.planned, 1, v);
  for (const auto& s : planned) xr.add(s.position.x), yr.add(s.position.y);
  for (const auto& pose : options.poses) {
    if (pose.position.size() <= v) continue;
    xr.add(pose.position[0]), yr.add(pose.position[v]);
  }
  padded(xr, 0.08);
  padded(yr, 0.08);
  figure.setBounds(xr.min, xr.max, yr.min, yr.max, true);
  // Obstacles (filled) under everything, then the planned polyline.
  for (const auto& obstacle : options.obstacles) {
    if (obstacle.center.size() <= v) continue;
    const PlotPoint c = projected_point(obstacle.center);
    std::vector<PlotPoint> outline;
    for (int i = 0; i < 72; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / 72;
      outline.push_back(
          {c.x + obstacle.radius * std::cos(angle), c.y + obstacle.radius * std::sin(angle)});
    }
    figure.addFilledPolygon(outline, "#8c8c8c", 0.35, "#555555");
  }
  if (!options.obstacles.empty()) figure.addLegendEntry("obstacles", "#8c8c8c", true, "square");
  const SeriesStyle planned_style{"#666666", "4,3"};
  if (!planned.empty()) {
    std::vector<PlotPoint> line;
    for (const auto& s : planned) line.push_back(s.position);
    figure.addStyledPolyline(line, planned_style, 1.3);
    figure.addLegendLine("RRT* polyline", planned_style);
  }
  const StyledSeries styled = styleSeries(paths, options.styles);
  // Comb teeth at most 15% of the larger extent.
  const double extent = std::max(xr.max - xr.min, yr.max - yr.min);
  const double comb_scale = max_curvature > 0 ? 0.15 * extent / max_curvature : 0.0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const SeriesStyle& style = styled.styles[k];
    const auto& samples = all_samples[k];
    if (options.details.combs) {
      std::vector<std::pair<PlotPoint, PlotPoint>> teeth;
      std::vector<PlotPoint> comb_outline;
      for (std::size_t i = 0; i < samples.size(); i += 3) {
        const auto& s = samples[i];
        const double len = std::isfinite(s.curvature) ? s.curvature * comb_scale : 0.0;
        const PlotPoint tip{s.position.x - len * s.normal.x, s.position.y - len * s.normal.y};
        teeth.push_back({s.position, tip});
        comb_outline.push_back(tip);
      }
      figure.addSegments(teeth, style.color, 0.6, 0.45);
      figure.addPolyline(comb_outline, style.color, 0.8, false, 0.6);
    }
    if (options.details.polygons) {
      for (const auto& segment : paths[k].path.segments) {
        if (const auto* bezier = std::get_if<BezierSegment>(&segment)) {
          std::vector<PlotPoint> polygon;
          const auto& cp = bezier->curve.controlPoints();
          for (Eigen::Index i = 0; i < cp.rows(); ++i) polygon.push_back({cp(i, 0), cp(i, v)});
          figure.addStyledPolyline(polygon, {style.color, "5,4"}, 1.0, 0.8);
          for (const auto& p : polygon) figure.addMarker(p, style.color, "square");
        }
      }
    }
  }
  drawStyledSeries(
      figure, styled, all_samples, [](const auto& s) { return s.position; }, 1.4, 2.2);
  bool kinds[3] = {false, false, false};
  for (const auto& pose : options.poses) {
    if (pose.position.size() <= v) continue;
    PlotPoint direction{0, 0};
    if (pose.heading.size() > v) direction = {pose.heading[0], pose.heading[v]};
    const char* shape = pose.kind == FigurePose::Kind::kStart  ? "circle"
                        : pose.kind == FigurePose::Kind::kGoal ? "square"
                                                               : "diamond";
    figure.addPose(projected_point(pose.position), direction, shape,
                   pose.kind == FigurePose::Kind::kStart);
    kinds[static_cast<int>(pose.kind)] = true;
  }
  if (kinds[0]) figure.addLegendPose("start (arrow: heading)", "circle", true);
  if (kinds[1]) figure.addLegendPose("goal (arrow: heading)", "square", false);
  if (kinds[2]) figure.addLegendPose("waypoints", "diamond", false);
  return figure.render();
}

bool curvatureAxisIsLog(const std::vector<double>& peaks) {
  double low = std::numeric_limits<double>::infinity(), high = 0.0;
  for (double p : peaks) {
    if (!std::isfinite(p) || p <= 1e-9) continue;
    low = std::min(low, p), high = std::max(high, p);
  }
  return high > 0 && high > 100.0 * low;
}

std::string curvatureProfileFigure(const std::string& title, const std::vector<LabelledPath>& paths,
                                   const FigureStyles* styles) {
  Range xr, yr;
  yr.add(0.0);
  std::vector<std::vector<PathSample>> all_samples;
  std::vector<double> peaks;
  for (const auto& labelled : paths) {
    all_samples.push_back(samplePath(labelled.path, 200));
    peaks.push_back(0.0);
    for (const auto& s : all_samples.back()) {
      xr.add(s.arc_length), yr.add(s.curvature);
      if (std::isfinite(s.curvature)) peaks.back() = std::max(peaks.back(), s.curvature);
    }
  }
  const bool log = curvatureAxisIsLog(peaks);
  SvgFigure figure(
      title, "arc length s (m)",
      log ? "curvature κ (1/m, log scale; smaller values on the axis)" : "curvature κ (1/m)");
  padded(xr, 0.02);
  if (!yr.valid() || yr.max <= 0) yr.max = 1.0;
  if (log) {
    // From a thirtieth of the smallest peak (a decade down) to above the largest.
    double low = std::numeric_limits<double>::infinity();
    for (double p : peaks) {
      if (std::isfinite(p) && p > 1e-9) low = std::min(low, p);
    }
    figure.setLogY(true);
    figure.setBounds(xr.min, xr.max, std::pow(10.0, std::floor(std::log10(low / 30))),
                     std::pow(10.0, std::ceil(std::log10(yr.max * 1.5))), false);
  } else {
    yr.max *= 1.08;
    figure.setBounds(xr.min, xr.max, 0.0, yr.max, false);
  }
  const StyledSeries styled = styleSeries(paths, styles);
  drawStyledSeries(
      figure, styled, all_samples,
      [](const auto& s) {
        return PlotPoint{s.arc_length, s.curvature};
      },
      1.3, 2.0);
  return figure.render();
}

std::string tradeoffFigure(const std::string& title, const std::vector<TradeoffPoint>& sweep,
                           const std::vector<TradeoffPoint>& others,
                           const std::vector<TradeoffSeries>& series, const FigureStyles* styles) {
  // Colours: the solver's with `styles`, else the palette in order; no two entries share colour
  // and shape.
  std::vector<std::pair<std::string, std::string>> used;
  std::size_t next = 0;
  const auto pick = [&](const std::string& solver, const std::string& shape) {
    std::size_t index = styles && !solver.empty() ? styles->solverIndex(solver) : next;
    for (std::size_t k = 0; k < 8; ++k) {
      if (std::find(used.begin(), used.end(), std::pair(plotColor(index + k), shape)) ==
          used.end()) {
        index += k;
        break;
      }
    }
    ++next;
    used.emplace_back(plotColor(index), shape);
    return plotColor(index);
  };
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
  const std::string sweep_color = pick(sweep.empty() ? "" : sweep.front().solver, "circle");
  figure.addPolyline(line, sweep_color, 1.5, false);
  for (const auto& p : line) figure.addMarker(p, sweep_color, "circle");
  if (!sweep.empty()) {
    figure.addLegendEntry("composite sweep", sweep_color, true, "circle");
  }
  static const char* shapes[] = {"square", "triangle", "diamond"};
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const std::string color = pick(shown[k].solver, shapes[k % 3]);
    figure.addMarker({shown[k].max_curvature, shown[k].length}, color, shapes[k % 3]);
    figure.addLegendEntry(shown[k].label, color, true, shapes[k % 3]);
  }
  for (std::size_t j = 0; j < series.size(); ++j) {
    const std::string color = pick(series[j].solver, "diamond");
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
