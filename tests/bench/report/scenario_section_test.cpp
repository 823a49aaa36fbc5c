// The per-scenario report section marks a row whose answer leaves a pose quantity free (its
// message carries kLeftFreeClause) and quotes the message under the table, so a pose error in
// the table is read with its reason; other rows are unmarked.
#include "bench/report/scenario_section.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/result_rows.hpp"

namespace smoothbench {
namespace {

TEST(ScenarioSection, RowsLeavingAPoseQuantityFreeAreMarkedWithTheirReason) {
  std::vector<ResultRow> rows;
  rows.push_back(testing::okRow("climb", "composite", "w1=0;w2=1", 11.5, 0.13));
  ResultRow dubins = testing::okRow("climb", "dubins", "end_pitch=path", 11.6, 0.47);
  dubins.message = "ok: climb angle 15 deg; " + std::string(kLeftFreeClause) + "end pitch";
  dubins.metrics->goal_heading_error_deg = 15.0;
  rows.push_back(dubins);
  const auto scenarios = scenariosOf(rows);
  ASSERT_EQ(scenarios.size(), 1u);
  std::vector<OutputFile> files;
  std::string md;
  writeScenarioSection(scenarios.front(), /*with_figures=*/false, files, md);
  EXPECT_NE(md.find("| dubins | "), std::string::npos) << md;
  EXPECT_NE(md.find("| ok † |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| composite |  | w1=0;w2=1 | ok † |"), std::string::npos) << md;
  EXPECT_NE(md.find("† dubins (end_pitch=path): ok: climb angle 15 deg; not checked, left free by "
                    "the solver: end pitch"),
            std::string::npos)
      << md;
  // Exactly one marked row and one note.
  std::size_t marks = 0;
  for (std::size_t at = md.find("†"); at != std::string::npos; at = md.find("†", at + 1)) ++marks;
  EXPECT_EQ(marks, 2u) << md;
}

}  // namespace
}  // namespace smoothbench
