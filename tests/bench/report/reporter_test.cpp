// The reporter: report.md and the CSV files of a small fixed ResultSet (reporter_fixture.hpp)
// compared byte for byte with committed golden files (tests/bench/report/golden/report/), SVG figures
// well-formed, output deterministic, and the numbers that matter (speed-up ratios, paired
// wins/losses, the median time ratio of an even count) checked against values worked out by hand.
//
// The test never writes the golden files. When a change of the report is intended, regenerate
// them with the separate command
//   cmake --build --preset release --target update-golden
// (it runs update_reporter_golden, built from tests/bench/update_reporter_golden.cpp), then review
// the diff of tests/bench/report/golden/ by eye before committing it.
#include "bench/report/reporter.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/io/path_json.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/tables/table_definition.hpp"
#include "reporter_fixture.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

using testing::kBezier1;
using testing::kDubins;
using testing::kGoldenDir;
using testing::kGoldenFiles;
using testing::testResults;
using testing::testTables;

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory, unique to this process (ctest runs tests in parallel).
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("smoothbench-" + std::to_string(getpid()) + "-reporter-test-" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(Reporter, MatchesGoldenFiles) {
  const fs::path dir = freshDir("golden");
  auto status = writeReport(testResults(), testTables(), dir);
  ASSERT_TRUE(status.ok()) << status.error();
  for (const auto& name : kGoldenFiles) {
    const std::string written = readFile(dir / name);
    ASSERT_FALSE(written.empty()) << name;
    EXPECT_EQ(written, readFile(kGoldenDir / name))
        << name << " differs from " << (kGoldenDir / name)
        << "; if the change is intended, run the update-golden target and review the diff";
  }
}

TEST(Reporter, TwoWritesAreIdentical) {
  const fs::path a = freshDir("a"), b = freshDir("b");
  ASSERT_TRUE(writeReport(testResults(), testTables(), a).ok());
  ASSERT_TRUE(writeReport(testResults(), testTables(), b).ok());
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const fs::path relative = fs::relative(entry.path(), a);
    EXPECT_EQ(readFile(entry.path()), readFile(b / relative)) << relative;
  }
  // report.md; 9 CSV files (table3, sweep, paired, failures, ranks, win_matrix, profiles,
  // paired_tests, trials); figures: the table's paths + curvature, the sweep's trade-off, paths +
  // curvature of s-curve (u-turn has no measured path), the 4 performance profiles and the 3 box
  // plots of the corpus family.
  EXPECT_EQ(files, 22);
}

// A minimal XML check: every tag closes in order, attributes are quoted, one root <svg>.
bool wellFormed(const std::string& xml, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  int roots = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return why = "unterminated tag", false;
    std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty()) return why = "empty tag", false;
    std::size_t quotes = 0;
    for (char c : tag) quotes += c == '"';
    if (quotes % 2) return why = "unbalanced quotes in <" + tag + ">", false;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return why = "bad </" + tag + ">", false;
      stack.pop_back();
      continue;
    }
    const bool self_closing = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    if (stack.empty()) ++roots;
    if (!self_closing) stack.push_back(name);
  }
  if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  if (roots != 1) return why = "expected one root element", false;
  if (xml.find("<svg ") != 0) return why = "does not start with <svg", false;
  if (xml.find("nan") != std::string::npos) return why = "holds nan", false;
  return true;
}

TEST(Reporter, FiguresAreWellFormedSvgAndEmbedded) {
  const fs::path dir = freshDir("svg");
  ASSERT_TRUE(writeReport(testResults(), testTables(), dir).ok());
  const std::string md = readFile(dir / "report.md");
  for (const char* name :
       {"table3-s-curve-paths.svg", "table3-s-curve-curvature.svg", "sweep-s-curve-tradeoff.svg"}) {
    const std::string svg = readFile(dir / "figures" / name);
    std::string why;
    EXPECT_TRUE(wellFormed(svg, why)) << name << ": " << why;
    EXPECT_NE(md.find(std::string("(figures/") + name + ")"), std::string::npos) << name;
  }
  // The paths figure holds the curves and the start and goal; control polygons and combs only
  // with --figure-details (tests/bench/report/svg_figure_test.cpp).
  const std::string paths = readFile(dir / "figures/table3-s-curve-paths.svg");
  EXPECT_EQ(paths.find("stroke-dasharray=\"5,4\""), std::string::npos);
  EXPECT_EQ(paths.find("<path d="), std::string::npos);
  EXPECT_NE(paths.find("start (arrow: heading)"), std::string::npos);
  std::string why;
  EXPECT_FALSE(wellFormed("<svg a=\"1\"><g></svg>", why));
  EXPECT_FALSE(wellFormed("<svg a=\"1><g/></svg>", why));
}

TEST(Reporter, SpeedupAndPairedOutcomesMatchHandComputedValues) {
  const fs::path dir = freshDir("numbers");
  ASSERT_TRUE(writeReport(testResults(), testTables(), dir).ok());
  const std::string md = readFile(dir / "report.md");
  // exact-bending 1000 µs vs composite w1=1 at 0.25 µs: 4000 times faster; intervals ±5 % each:
  // [950 / 0.2625, 1050 / 0.2375] = [3619.05, 4421.05].
  EXPECT_NE(md.find("composite (w1=1;w2=0) is 4000× (interval 3619–4421×) faster than "
                    "exact-bending"),
            std::string::npos);
  // dubins 0.1 µs [0.095, 0.13] vs composite w1=1 at 0.25 µs [0.2375, 0.2625]: 2.5 times slower,
  // [0.2375 / 0.13, 0.2625 / 0.095] = [1.827, 2.763].
  EXPECT_NE(md.find("composite (w1=1;w2=0) is 2.5× (interval 1.827–2.763×) slower than dubins "
                    "(radius=2)"),
            std::string::npos);
  // The dubins row's interval reaches 30 % above its median: flagged in its scenario's table.
  EXPECT_NE(md.find("| 0.1 (±30%) |"), std::string::npos);
  EXPECT_EQ(md.find("| 0.25 (±"), std::string::npos);  // ±5 %: not flagged
  const std::string paired = readFile(dir / "paired.csv");
  // s-curve, composite w1=0.5 (6.2, 0.3) vs exact-bending (6.25, 0.25): shorter, more curved;
  // time ratio 1000 / 0.25.
  // Then both feasible, ∫κ²ds 0.25 each (a tie), no trial.
  EXPECT_NE(paired.find("s-curve,composite,exact-bending,,w1=0.5;w2=0.5,ok,ok,6.2,6.25,win,0.3,"
                        "0.25,loss,"
                        "0.25,1000,4000,1,1,0.25,0.25,tie,,3619.047619047619,4421.0526315789475\n"),
            std::string::npos)
      << paired;
  // u-turn: exact-bending failed -> baseline_failed in every metric (never a win), no time
  // ratio, no value of the failed row.
  EXPECT_NE(paired.find("u-turn,composite,exact-bending,,w1=0;w2=1,ok,not_converged,9,,baseline_"
                        "failed,1,,baseline_failed,0.4,,,1,0,0.25,,baseline_failed,,,\n"),
            std::string::npos)
      << paired;
  // Dubins (6.09, 0.5) vs composite w1=1 (6.11, 0.5): longer, tie in curvature.
  EXPECT_NE(paired.find("s-curve,composite,dubins,radius=2,w1=1;w2=0,ok,ok,6.11,6.09,loss,0.5,0.5,"
                        "tie,"),
            std::string::npos)
      << paired;
}

TEST(Reporter, MedianTimeRatioOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  // Two composite settings against one exact-bending row: time ratios 1000/0.5 = 2000 and
  // 1000/0.25 = 4000; their median is 3000 (the upper middle one would say 4000).
  ResultSet set;
  set.rows.push_back(testing::row("s", "composite", "w1=1;w2=0", 6.0, 0.5, 0.5, ""));
  set.rows.push_back(testing::row("s", "composite", "w1=0;w2=1", 6.1, 0.4, 0.25, ""));
  set.rows.push_back(testing::row("s", "exact-bending", "", 6.2, 0.3, 1000.0, ""));
  const fs::path dir = freshDir("even-median");
  ASSERT_TRUE(writeReport(set, {}, dir).ok());
  const std::string md = readFile(dir / "report.md");
  EXPECT_NE(md.find("| exact-bending | 2 | 2 / 0 / 0 | 0 / 2 / 0 | 0 / 0 / 2 | 0 | 0 | 0 | 0 | 0 | "
                    "3000× |"),
            std::string::npos)
      << md;
}

TEST(Reporter, NumbersInTablesHaveFourSignificantDigits) {
  EXPECT_EQ(formatReportNumber(6.30271), "6.303");
  EXPECT_EQ(formatReportNumber(0.17966), "0.1797");
  EXPECT_EQ(formatReportNumber(123456.0), "1.235e+05");
  EXPECT_EQ(formatReportNumber(std::nullopt), "—");
  EXPECT_EQ(formatReportNumber(std::nan("")), "—");
}

TEST(PathJson, ReadsEverySegmentTypeAndNamesErrors) {
  auto path = parsePathJson(kDubins);
  ASSERT_TRUE(path.ok()) << path.error();
  ASSERT_EQ(path->segments.size(), 3u);
  // The arc starts at center + radius·(cos, sin)(start_angle) = (0, 0).
  const Point start = segmentPoint(path->segments[0], 0.0);
  EXPECT_NEAR(start[0], 0.0, 1e-12);
  EXPECT_NEAR(start[1], 0.0, 1e-12);
  EXPECT_NEAR(segmentCurvature(path->segments[0], 0.5), 0.5, 1e-12);
  EXPECT_EQ(segmentCurvature(path->segments[1], 0.5), 0.0);
  auto bezier = parsePathJson(std::string(R"({"segments":)") + kBezier1 + "}");
  ASSERT_TRUE(bezier.ok()) << bezier.error();
  EXPECT_EQ(segmentTypeName(bezier->segments[0]), "bezier");

  auto bad = parsePathJson(R"([{"type":"spline"}])");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("segments[0].type' = \"spline\""), std::string::npos) << bad.error();
  auto no_radius = parsePathJson(R"([{"type":"arc","center":[0,0],"start_angle":0,"sweep":1}])");
  ASSERT_FALSE(no_radius.ok());
  EXPECT_NE(no_radius.error().find("segments[0].radius"), std::string::npos) << no_radius.error();
}

}  // namespace
}  // namespace smoothbench
