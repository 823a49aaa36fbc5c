// The report's Section 6 part: which scenarios it covers, its table cells (planning time, the
// polyline's discrete curvature in its own column, κmax not shown for a polyline) and its figures
// (obstacles filled, the planned polyline, start, goal and waypoints drawn; 3D as xy and xz).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/report/section6_report.hpp"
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

Path line(const Point& a, const Point& b) {
  Path path;
  path.dim = static_cast<int>(a.size());
  path.segments.push_back(LineSegment{a, b});
  return path;
}

TEST(Section6Report, NothingWithoutWaypointsObstaclesOrPlan) {
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  std::string md = "before\n";
  writeSection6Report({testing::okRow("plain", "composite", "w1=0;w2=1", 6.0, 0.2)}, files, md);
  EXPECT_EQ(md, "before\n");
  EXPECT_TRUE(files.empty());
}

TEST(Section6Report, TableAndFiguresOfAPlannedSpatialScene) {
  ResultRow curve = testing::okRow("scene", "composite", "w1=0;w2=1", 12.5, 0.375);
  curve.dim = 3;
  curve.path = line(point(0, 0, 0), point(4, 4, 2));
  curve.obstacles = {Obstacle{point(2, 1, 1), 0.5}, Obstacle{point(1, 3, 0), 0.25}};
  Path polyline = line(point(0, 0, 0), point(2, 2, 1));
  polyline.segments.push_back(LineSegment{point(2, 2, 1), point(4, 4, 2)});
  curve.planned_path = polyline;
  curve.planning_time_us = 1234.0;
  curve.time_median_us = 17.0;
  curve.metrics->clearance = 0.125;
  curve.metrics->collision_free = true;
  ResultRow poly = curve;
  poly.solver = "ompl-smoothing";
  poly.params = "";
  poly.path = polyline;
  poly.metrics->max_curvature = 0.0;
  poly.metrics->discrete_max_curvature = 0.8125;
  ResultRow tagged = testing::okRow("waypoints-only", "composite", "", 3.0, 1.0);
  tagged.tags = "paper section6";
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  std::string md;
  writeSection6Report({curve, poly, tagged}, files, md);
  // The body only: the report writes the heading (bench/report/report_sections.hpp).
  EXPECT_EQ(count(md, "## Section 6"), 0u);
  EXPECT_EQ(md.rfind("The paper's section 6", 0), 0u);
  EXPECT_NE(md.find("### scene"), std::string::npos);
  EXPECT_NE(md.find("### waypoints-only"), std::string::npos);
  EXPECT_NE(md.find("RRT* polyline: 3 vertices, planning time 1234 µs."), std::string::npos) << md;
  EXPECT_NE(md.find("| composite | w1=0;w2=1 | ok | 1 | 12.5 | 0.375 | — | 0 | 0.125 | yes | 1234 "
                    "| 17 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| ompl-smoothing |  | ok | 2 | 12.5 | — | 0.8125 | 0 | 0.125 | yes | 1234 |"),
            std::string::npos)
      << md;
  // Figures: scene xy and xz (3D), waypoints-only xy.
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].first, "figures/section6-scene-xy.svg");
  EXPECT_EQ(files[1].first, "figures/section6-scene-xz.svg");
  EXPECT_EQ(files[2].first, "figures/section6-waypoints-only-xy.svg");
  for (std::size_t i = 0; i < 2; ++i) {
    // Two filled obstacles, the polyline, two paths; start, goal and the one planned waypoint.
    EXPECT_EQ(count(files[i].second, "fill-opacity="), 2u) << files[i].first;
    EXPECT_EQ(count(files[i].second, "<polyline"), 3u) << files[i].first;
    EXPECT_NE(files[i].second.find("RRT* polyline"), std::string::npos);
    EXPECT_EQ(count(files[i].second, "class=\"pose\""), 3u) << files[i].first;
    EXPECT_NE(files[i].second.find("waypoints"), std::string::npos);
    // The two solvers' lines differ in colour (composite first: the palette's blue).
    EXPECT_NE(files[i].second.find("stroke=\"#0072b2\""), std::string::npos);
    EXPECT_NE(files[i].second.find("stroke=\"#d55e00\""), std::string::npos);
  }
  EXPECT_NE(md.find("![section6-scene xz](figures/section6-scene-xz.svg)"), std::string::npos);
}

}  // namespace
}  // namespace smoothbench
