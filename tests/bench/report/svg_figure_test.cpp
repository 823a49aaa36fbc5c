// The figures' style rules (bench/report/svg_figure.hpp): no two series of a figure look alike,
// one configuration looks the same in every figure, sweeps are one ramp entry, the legend stays
// on the canvas, the curvature axis goes logarithmic for a spike, tick labels are compact, the
// paths figures draw control polygons and combs only when asked and mark start and goal.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "bench/report/report_options.hpp"
#include "bench/report/svg_figure.hpp"
#include "support/points.hpp"
#include "support/result_rows.hpp"

namespace smoothbench {
namespace {

using testing::point;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Path arc(double bend) {
  ControlPoints cp(4, 2);
  cp << 0, 0, 1, bend, 2, bend, 3, 0;
  Path path;
  path.dim = 2;
  path.segments.push_back(BezierSegment{BezierCurve(cp)});
  return path;
}

std::vector<LabelledPath> fortySeries() {
  // 20 solvers with one to three settings each, more than the palette's 8 colours.
  std::vector<LabelledPath> series;
  for (int s = 0; series.size() < 40; ++s) {
    for (int k = 0; k <= s % 3 && series.size() < 40; ++k) {
      const std::string solver = "solver-" + std::to_string(s);
      const std::string params = "radius=" + std::to_string(k + 10 * s);
      series.push_back({solver + " " + params, arc(0.1 * s), solver, params});
    }
  }
  return series;
}

TEST(SvgFigureStyle, NoTwoSeriesOfAFigureShareColourAndDash) {
  const auto series = fortySeries();
  const StyledSeries styled = styleSeries(series, nullptr);
  ASSERT_EQ(styled.styles.size(), series.size());
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& style : styled.styles) {
    EXPECT_TRUE(seen.insert({style.color, style.dash}).second) << style.color << " " << style.dash;
  }
  // A sweep of 40 settings of one solver: distinct ramp colours, one legend entry.
  std::vector<LabelledPath> sweep;
  for (int i = 0; i < 40; ++i) {
    const std::string params = "w1=" + std::to_string(i / 39.0) + ";w2=1";
    sweep.push_back({"composite " + params, arc(0.05 * i), "composite", params});
  }
  const StyledSeries ramp = styleSeries(sweep, nullptr);
  seen.clear();
  for (const auto& style : ramp.styles) {
    EXPECT_TRUE(seen.insert({style.color, style.dash}).second) << style.color << " " << style.dash;
  }
  ASSERT_EQ(ramp.legend.size(), 1u);
  EXPECT_FALSE(ramp.legend[0].ramp.empty());
  EXPECT_NE(ramp.legend[0].label.find("composite ×40: w1 0 → 1"), std::string::npos)
      << ramp.legend[0].label;
  const std::string svg = curvatureProfileFigure("sweep", sweep);
  EXPECT_EQ(count(svg, "<polyline"), 40u);
  EXPECT_EQ(count(svg, "<text x=") - count(svg, "text-anchor"), 1u) << "one legend label";
}

TEST(SvgFigureStyle, OneConfigurationKeepsItsStyleAcrossFigures) {
  FigureStyles run;
  for (const char* solver : {"composite", "exact-length", "dubins", "ompl-smoothing"}) {
    run.add(solver, "");
  }
  run.add("dubins", "radius=2");
  const LabelledPath composite{"composite", arc(1), "composite", ""};
  const LabelledPath dubins{"dubins", arc(2), "dubins", "radius=2"};
  const LabelledPath ompl{"ompl", arc(3), "ompl-smoothing", ""};
  const StyledSeries a = styleSeries({composite, dubins, ompl}, &run);
  const StyledSeries b = styleSeries({ompl, dubins}, &run);
  EXPECT_EQ(a.styles[1], b.styles[1]);
  EXPECT_EQ(a.styles[2], b.styles[0]);
  // Different solvers, different colours (the palette has 8 before anything repeats).
  EXPECT_NE(a.styles[0].color, a.styles[2].color);
  // A second setting of one solver: the solver's colour, another dash.
  const StyledSeries c = styleSeries({{"d", arc(1), "dubins", ""}, dubins}, &run);
  EXPECT_EQ(c.styles[0].color, c.styles[1].color);
  EXPECT_NE(c.styles[0].dash, c.styles[1].dash);
}

TEST(SvgFigureLayout, LegendOfFortyLongEntriesStaysOnTheCanvas) {
  SvgFigure figure("t", "x", "y");
  figure.setBounds(0, 1, 0, 1, false);
  for (int i = 0; i < 40; ++i) {
    figure.addLegendLine(std::string(80, 'a' + static_cast<char>(i % 26)), seriesStyle(i));
  }
  const FigureLayout layout = figure.layout();
  EXPECT_GE(layout.legend_columns, 2u);
  EXPECT_LE(layout.legend_right, layout.canvas_width);
  EXPECT_LE(layout.legend_bottom, layout.canvas_height);
  const std::string svg = figure.render();
  EXPECT_NE(svg.find(fmt::format("width=\"{}\"", layout.canvas_width)), std::string::npos);
  // Every label is there, shortened, none cut off: its text ends with "…".
  EXPECT_EQ(count(svg, "…</text>"), 40u);
  // Each label's estimated extent (6.8 px per character) ends inside the canvas.
  const std::regex text(R"re(<text x="([0-9.]+)" y="[0-9.]+">([^<]*)</text>)re");
  std::size_t labels = 0;
  for (std::sregex_iterator it(svg.begin(), svg.end(), text), end; it != end; ++it) {
    const double x = std::stod((*it)[1]);
    std::size_t chars = 0;
    for (unsigned char ch : (*it)[2].str()) chars += (ch & 0xC0) != 0x80 ? 1 : 0;
    EXPECT_LE(x + 6.8 * static_cast<double>(chars), layout.canvas_width) << (*it)[2];
    ++labels;
  }
  EXPECT_EQ(labels, 40u);
}

TEST(SvgFigureAxes, CurvatureAxisIsLogarithmicForASpikeWithCompactTicks) {
  EXPECT_TRUE(curvatureAxisIsLog({0.5, 0.8, 1e12}));
  EXPECT_FALSE(curvatureAxisIsLog({0.5, 20.0}));
  EXPECT_FALSE(curvatureAxisIsLog({0.0, 3.0}));  // a polyline's zero is no peak
  SvgFigure figure("k", "s", "κ");
  figure.setLogY(true);
  figure.setBounds(0, 10, 1e-3, 1e13, false);
  const std::string svg = figure.render();
  EXPECT_NE(svg.find(">1e12</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">1k</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">0.001</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("000000"), std::string::npos) << svg;
  EXPECT_EQ(compactNumber(1e12, 1e12), "1e12");
  EXPECT_EQ(compactNumber(2500, 500), "2.5k");
  EXPECT_EQ(compactNumber(250000, 50000), "250k");
  EXPECT_EQ(compactNumber(3e6, 1e6), "3e6");
  EXPECT_EQ(compactNumber(0.25, 0.05), "0.25");
  EXPECT_EQ(compactNumber(3e-4, 1e-4), "3e-4");
  EXPECT_EQ(compactNumber(-1.5, 0.5), "-1.5");
  EXPECT_EQ(compactNumber(1e-17, 0.5), "0");
  EXPECT_EQ(compactNumber(9.99e11, 1e11), "1e12");
  // A linear axis of a huge range is labelled compactly too, never with long digit runs.
  SvgFigure linear("k", "s", "κ");
  linear.setBounds(0, 1, 0, 4e12, false);
  const std::string lin = linear.render();
  EXPECT_NE(lin.find(">2e12</text>"), std::string::npos) << lin;
  EXPECT_EQ(lin.find("000000"), std::string::npos);
}

TEST(SvgFigurePaths, PolygonsAndCombsOnlyWhenAskedStartAndGoalMarked) {
  ResultRow row = testing::okRow("s", "composite", "", 3.2, 1.0);
  row.path = arc(1.0);
  const std::vector<LabelledPath> paths = {{"composite", row.path, "composite", ""}};
  PathsFigureOptions options;
  options.poses = scenarioPoses({&row});
  ASSERT_EQ(options.poses.size(), 2u);
  EXPECT_EQ(options.poses[0].kind, FigurePose::Kind::kStart);
  EXPECT_NEAR(options.poses[1].position[0], 3.0, 1e-12);
  EXPECT_NEAR(options.poses[0].heading[1], std::sqrt(0.5), 1e-12);  // towards (1, 1)
  const std::string plain = pathsFigure("p", paths, PathProjection::kXY, options);
  EXPECT_EQ(count(plain, "stroke-dasharray=\"5,4\""), 0u);  // no control polygon
  EXPECT_EQ(count(plain, "<path d="), 0u);                  // no comb
  EXPECT_EQ(count(plain, "class=\"pose\""), 2u);
  EXPECT_NE(plain.find("start (arrow: heading)"), std::string::npos);
  EXPECT_NE(plain.find("goal (arrow: heading)"), std::string::npos);
  options.details = *parseFigureDetailsOption("polygons,combs");
  const std::string detailed = pathsFigure("p", paths, PathProjection::kXY, options);
  EXPECT_EQ(count(detailed, "stroke-dasharray=\"5,4\""), 1u);
  EXPECT_EQ(count(detailed, "<path d="), 1u);
  EXPECT_EQ(pathsFigureContents(options.details),
            "paths, control polygons (dashed), curvature combs");
  // Obstacles are filled, semi-transparent.
  options.obstacles = {Obstacle{point(1.5, 0.2), 0.3}};
  const std::string scene = pathsFigure("p", paths, PathProjection::kXY, options);
  EXPECT_EQ(count(scene, "fill-opacity=\"0.35\""), 1u);
}

TEST(FigureDetailsOption, ParsesACommaListAndNamesTheFlagValueAndRule) {
  const auto none = parseFigureDetailsOption("");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->polygons || none->combs);
  EXPECT_FALSE(parseFigureDetailsOption("none")->polygons);
  EXPECT_TRUE(parseFigureDetailsOption("combs")->combs);
  EXPECT_FALSE(parseFigureDetailsOption("combs")->polygons);
  const auto bad = parseFigureDetailsOption("polygons,comb");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("--figure-details 'polygons,comb'"), std::string::npos);
  EXPECT_NE(bad.error().find("'comb'"), std::string::npos);
  EXPECT_NE(bad.error().find("comma list of polygons, combs"), std::string::npos);
  EXPECT_FALSE(parseFigureDetailsOption("polygons,").ok());
}

}  // namespace
}  // namespace smoothbench
