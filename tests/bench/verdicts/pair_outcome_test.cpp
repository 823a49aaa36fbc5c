// Every outcome of a pair, and the rules under it: feasibility (status ok and collision-free)
// and metrics a path defines (a kinked polyline has no κmax).
#include "bench/verdicts/pair_outcome.hpp"

#include <gtest/gtest.h>

#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "support/verdict_rows.hpp"

namespace smoothbench {
namespace {

using testing::collidingRow;
using testing::failedRow;
using testing::kinkedRow;
using testing::verdictRow;

TEST(Feasibility, OkAndCollisionFreeOnly) {
  EXPECT_TRUE(isFeasible(verdictRow("s", "a", "", 1, 1)));
  EXPECT_FALSE(isFeasible(collidingRow("s", "a", 1)));
  for (const char* status : {"constraint_violation", "inaccurate_metric", "not_converged",
                             "unsupported", "collision", "error"}) {
    ResultRow row = verdictRow("s", "a", "", 1, 1);
    row.status = status;
    EXPECT_FALSE(isFeasible(row)) << status;
  }
}

TEST(Feasibility, AKinkedPathDefinesNoCurvature) {
  const ResultRow polyline = kinkedRow("s", "p", 5);
  EXPECT_TRUE(definesMetric(polyline, "length"));
  EXPECT_FALSE(definesMetric(polyline, "max_curvature"));
  EXPECT_FALSE(definesMetric(polyline, "bending_energy"));
  EXPECT_FALSE(comparableValue(polyline, "max_curvature").has_value());
  EXPECT_EQ(comparableValue(polyline, "length"), 5.0);
  // A straight polyline (no kink) does define κ = 0, and G1 to rounding is G1.
  ResultRow straight = kinkedRow("s", "p", 5);
  straight.metrics->max_tangent_jump_deg = 1e-9;
  EXPECT_EQ(comparableValue(straight, "max_curvature"), 0.0);
}

TEST(Feasibility, TheFeasibleColumnIsDerivedAndCheckedOnReading) {
  const ResultColumn* column = findResultColumn("feasible");
  ASSERT_NE(column, nullptr);
  ResultRow ok = verdictRow("s", "a", "", 1, 1);
  ResultRow colliding = collidingRow("s", "a", 1);
  EXPECT_EQ(std::get<long>(column->get(ok)), 1);
  EXPECT_EQ(std::get<long>(column->get(colliding)), 0);
  EXPECT_TRUE(column->set(ok, CellValue{1L}));
  const Status wrong = column->set(colliding, CellValue{1L});
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().find("must be 1 exactly when status is ok"), std::string::npos);
}

TEST(PairOutcome, WinLossTieOnlyBetweenFeasibleRows) {
  const ResultRow a = verdictRow("s", "ref", "", 10, 0.5);
  const ResultRow b = verdictRow("s", "base", "", 12, 0.4);
  EXPECT_EQ(comparePair(a, b, "length"), PairOutcome::kWin);
  EXPECT_EQ(comparePair(a, b, "max_curvature"), PairOutcome::kLoss);
  const ResultRow c = verdictRow("s", "base", "", 10 * (1 + 5e-7), 0.5);
  EXPECT_EQ(comparePair(a, c, "length"), PairOutcome::kTie);
  const ResultRow d = verdictRow("s", "base", "", 10 * (1 + 2e-6), 0.5);
  EXPECT_EQ(comparePair(a, d, "length"), PairOutcome::kWin);
}

TEST(PairOutcome, ACollidingPathIsAFailureEvenWhenShorter) {
  const ResultRow ours = verdictRow("s", "ref", "", 10, 0.5);
  const ResultRow through_obstacle = collidingRow("s", "base", 8);
  EXPECT_EQ(comparePair(ours, through_obstacle, "length"), PairOutcome::kBaselineFailed);
  EXPECT_EQ(comparePair(through_obstacle, ours, "length"), PairOutcome::kReferenceFailed);
  EXPECT_EQ(comparePair(through_obstacle, through_obstacle, "length"), PairOutcome::kBothFailed);
}

TEST(PairOutcome, UnsupportedIsNotApplicableAndKinksAreNotComparable) {
  const ResultRow ours = verdictRow("s", "ref", "", 10, 0.5);
  const ResultRow unsupported = failedRow("s", "base", "", "unsupported", "no 3D");
  EXPECT_EQ(comparePair(ours, unsupported, "length"), PairOutcome::kNotApplicable);
  EXPECT_EQ(comparePair(unsupported, ours, "max_curvature"), PairOutcome::kNotApplicable);
  const ResultRow failed = failedRow("s", "base", "", "not_converged", "");
  EXPECT_EQ(comparePair(ours, failed, "length"), PairOutcome::kBaselineFailed);
  const ResultRow polyline = kinkedRow("s", "base", 9);
  EXPECT_EQ(comparePair(ours, polyline, "max_curvature"), PairOutcome::kNotComparable);
  EXPECT_EQ(comparePair(ours, polyline, "bending_energy"), PairOutcome::kNotComparable);
  EXPECT_EQ(comparePair(ours, polyline, "length"), PairOutcome::kLoss);
  // A failure outranks comparability.
  EXPECT_EQ(comparePair(failed, polyline, "max_curvature"), PairOutcome::kReferenceFailed);
  // Untimed rows: time is not comparable.
  EXPECT_EQ(comparePair(ours, verdictRow("s", "b", "", 1, 1), "time_median_us"),
            PairOutcome::kNotComparable);
}

TEST(PairOutcome, NamesAreTheContract) {
  std::vector<std::string> names;
  for (const PairOutcome outcome : kPairOutcomes) names.emplace_back(pairOutcomeName(outcome));
  EXPECT_EQ(names,
            (std::vector<std::string>{"win", "loss", "tie", "reference_failed", "baseline_failed",
                                      "both_failed", "not_applicable", "not_comparable"}));
}

}  // namespace
}  // namespace smoothbench
