// Claim (8), frontier-excess-below-5-percent (data/claims.json): a ratio predicate whose pairs
// are made by a derived parameter ("pair": the bounded-curvature row whose kappa_max equals the
// composite row's max_curvature). On hand-made rows where it holds, where it fails, where an
// unpaired frontier row would decide it wrongly, and where it does not apply; the pairing's
// parse errors; and the pairing of a row the committed frontier table derives.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/claims/claim_evaluation.hpp"
#include "bench/tables/table_definition.hpp"
#include "solvers/parameters.hpp"
#include "support/result_rows.hpp"

namespace smoothbench {
namespace {

const std::filesystem::path kSource = SMOOTHBENCH_SOURCE_DIR;

ClaimDefinition committedClaim() {
  auto claims = loadClaimDefinitions(kSource / "data" / "claims.json");
  EXPECT_TRUE(claims) << (claims ? "" : claims.error());
  if (!claims) return {};
  const auto it = std::find_if(claims->begin(), claims->end(), [](const ClaimDefinition& c) {
    return c.id == "frontier-excess-below-5-percent";
  });
  EXPECT_NE(it, claims->end());
  return it == claims->end() ? ClaimDefinition{} : *it;
}

// A bounded-curvature row as a derived table row writes it: kappa_max in round-trip form.
ResultRow frontierRow(double kappa_max, double length) {
  return testing::okRow("s", "bounded-curvature", formatParams({{"kappa_max", kappa_max}}), length,
                        kappa_max);
}

ClaimEvaluation evaluate(const ClaimDefinition& claim, const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> pointers;
  for (const auto& row : rows) pointers.push_back(&row);
  return evaluateClaim(claim, pointers);
}

// κmax values that are not short decimals, as a measured max curvature is.
const double kSharp = 3.323067530714112;
const double kSmooth = 0.5773502691896262;

TEST(FrontierClaim, IsEvaluatedFromTheCommittedFile) {
  const ClaimDefinition claim = committedClaim();
  EXPECT_TRUE(claim.needs.empty()) << claim.needs;
  ASSERT_EQ(claim.predicates.size(), 1u);
  const ClaimPredicate& p = claim.predicates[0];
  EXPECT_EQ(p.kind, PredicateKind::kRatio);
  EXPECT_EQ(p.relation, "at_most");
  EXPECT_EQ(p.bound, 1.05);
  ASSERT_TRUE(p.pair);
  EXPECT_EQ(p.pair->param, "kappa_max");
  EXPECT_FALSE(p.pair->param_on_a);
  EXPECT_EQ(p.pair->metric, "max_curvature");
  EXPECT_FALSE(claim.depends_on_timing);
}

TEST(FrontierClaim, HoldsWhenEveryCompositeIsWithinFivePercentOfItsOwnFrontierRow) {
  const ClaimDefinition claim = committedClaim();
  std::vector<ResultRow> rows = {
      testing::okRow("s", "composite", "w1=1;w2=0", 6.136, kSharp),
      testing::okRow("s", "composite", "w1=0;w2=1", 6.821, kSmooth),
      frontierRow(kSharp, 6.130),   // 1.00098
      frontierRow(kSmooth, 6.655),  // 1.02494
      // The scenario's own frontier row (K = 1) pairs with no composite row: paired with the
      // E2-only curve it would give 6.821 / 6.388 = 1.068 and fail the claim.
      frontierRow(1.0, 6.388)};
  const ClaimEvaluation holds = evaluate(claim, rows);
  EXPECT_EQ(holds.verdict, ClaimVerdict::kHolds) << holds.detail;
  EXPECT_NE(holds.detail.find("length ratio composite w1=0;w2=1 6.821 / bounded-curvature "
                              "kappa_max=0.5773502691896262 6.655 = 1.02494 <= 1.05 (holds)"),
            std::string::npos)
      << holds.detail;
  EXPECT_EQ(holds.detail.find("kappa_max=1 "), std::string::npos) << holds.detail;
  EXPECT_EQ(holds.detail.find("skipped"), std::string::npos) << holds.detail;

  // One composite setting more than 5 % longer than its frontier row fails the claim.
  rows[3].metrics->length = 6.4;  // 6.821 / 6.4 = 1.0658
  const ClaimEvaluation fails = evaluate(claim, rows);
  EXPECT_EQ(fails.verdict, ClaimVerdict::kFails) << fails.detail;
  EXPECT_EQ(fails.detail.rfind("length ratio composite w1=0;w2=1 6.821 / bounded-curvature", 0), 0u)
      << fails.detail;
  // Exactly at the bound still holds (at_most).
  rows[3].metrics->length = 6.821 / 1.05 * (1 + 1e-12);
  EXPECT_EQ(evaluate(claim, rows).verdict, ClaimVerdict::kHolds);
}

TEST(FrontierClaim, NotApplicableWithoutAPairedFrontierRow) {
  const ClaimDefinition claim = committedClaim();
  // Only the scenario setting's K = 1: no composite κmax equals it.
  const ClaimEvaluation unpaired = evaluate(
      claim,
      {testing::okRow("s", "composite", "w1=1;w2=0", 6.136, kSharp), frontierRow(1.0, 6.388)});
  EXPECT_EQ(unpaired.verdict, ClaimVerdict::kNotApplicable) << unpaired.detail;
  EXPECT_NE(unpaired.detail.find("no row bounded-curvature whose kappa_max equals the "
                                 "max_curvature of a row composite"),
            std::string::npos)
      << unpaired.detail;
  // A paired frontier row that failed (infeasible) is skipped, so nothing counts.
  std::vector<ResultRow> rows = {testing::okRow("s", "composite", "w1=1;w2=0", 6.136, kSharp),
                                 frontierRow(kSharp, 6.130)};
  rows[1].status = "infeasible";
  rows[1].metrics.reset();
  const ClaimEvaluation skipped = evaluate(claim, rows);
  EXPECT_EQ(skipped.verdict, ClaimVerdict::kNotApplicable) << skipped.detail;
  EXPECT_NE(skipped.detail.find("1 skipped"), std::string::npos) << skipped.detail;
  // No frontier row at all.
  EXPECT_EQ(evaluate(claim, {testing::okRow("s", "composite", "w1=1;w2=0", 6.136, kSharp)}).verdict,
            ClaimVerdict::kNotApplicable);
}

TEST(FrontierClaim, PairingMatchesToARelativeOneInABillionEitherWayRound) {
  // The parameter on the a side: a = bounded-curvature, b = composite.
  auto claims = parseClaimDefinitions(R"({"claims": [{"id": "c", "paper_words": "w",
      "section": "s", "predicates": [{"kind": "ratio", "metric": "length", "relation": "at_least",
      "bound": 0.95, "a": {"solver": "bounded-curvature"}, "b": {"solver": "composite"},
      "pair": {"a_param": "kappa_max", "b_metric": "max_curvature"}}]}]})",
                                      "test");
  ASSERT_TRUE(claims) << claims.error();
  const ClaimDefinition& claim = claims->front();
  ASSERT_TRUE(claim.predicates[0].pair);
  EXPECT_TRUE(claim.predicates[0].pair->param_on_a);
  std::vector<ResultRow> rows = {testing::okRow("s", "composite", "w1=1;w2=0", 6.0, kSharp),
                                 frontierRow(kSharp * (1 + 5e-10), 5.9)};
  EXPECT_EQ(evaluate(claim, rows).verdict, ClaimVerdict::kHolds);
  rows[1] = frontierRow(kSharp * (1 + 5e-9), 5.9);
  EXPECT_EQ(evaluate(claim, rows).verdict, ClaimVerdict::kNotApplicable);
}

TEST(FrontierClaim, BadPairingNamesTheFieldAndTheRule) {
  const std::string head = R"({"claims": [{"id": "c", "paper_words": "w", "section": "s",
      "predicates": [{"kind": "ratio", "metric": "length", "relation": "at_most", "bound": 1.05,
      "a": {"solver": "composite"}, "b": {"solver": "bounded-curvature"}, "pair": )";
  struct Case {
    std::string pair, message;
  };
  for (const Case& c : {
           Case{R"({"a_metric": "max_curvature"})", "must be {\"a_metric\": column"},
           Case{R"({"a_metric": "max_curvature", "b_param": "kappa_max", "a_param": "x"})",
                "must be {\"a_metric\": column"},
           Case{R"({"a_metric": "colour", "b_param": "kappa_max"})",
                "must be a numeric result column"},
           Case{R"({"a_metric": "max_curvature", "b_parameter": "kappa_max"})", "unknown key"},
           Case{R"("kappa_max")", "must be {\"a_metric\": column"},
       }) {
    auto claims = parseClaimDefinitions(head + c.pair + "}]}]}", "claims.json");
    ASSERT_FALSE(claims) << c.pair;
    EXPECT_NE(claims.error().find(c.message), std::string::npos) << claims.error();
    EXPECT_NE(claims.error().find("claims[0].predicates[0].pair"), std::string::npos)
        << claims.error();
  }
}

// The committed frontier table derives kappa_max from the composite row's max_curvature; the row
// it then names is the one the claim pairs with that composite row.
TEST(FrontierClaim, PairsTheRowsTheCommittedFrontierTableDerives) {
  auto tables = loadTableDefinitions(kSource / "data" / "tables");
  ASSERT_TRUE(tables) << tables.error();
  const auto table = std::find_if(tables->begin(), tables->end(),
                                  [](const TableDefinition& t) { return t.id == "frontier"; });
  ASSERT_NE(table, tables->end());
  const auto derived = std::find_if(table->rows.begin(), table->rows.end(), [](const auto& row) {
    return row.derived.count("kappa_max") &&
           row.derived.at("kappa_max").from_row == "Proposed, w1 = 0.5, w2 = 0.5";
  });
  ASSERT_NE(derived, table->rows.end());
  EXPECT_FALSE(derived->timed);
  const double kappa = 0.59631994909272;
  const std::vector<ResultRow> composite = {
      testing::okRow("paper-ex1", "composite", "w1=0.5;w2=0.5", 6.797894757301282, kappa)};
  auto settings = resolveRowSettings(*table, *derived, "paper-ex1", composite);
  ASSERT_TRUE(settings) << settings.error();
  std::vector<ResultRow> rows = composite;
  rows.push_back(
      testing::okRow("paper-ex1", "bounded-curvature", formatParams(*settings), 6.6, kappa));
  const ClaimEvaluation holds = evaluate(committedClaim(), rows);
  EXPECT_EQ(holds.verdict, ClaimVerdict::kHolds) << holds.detail;
  rows.back().metrics->length = 6.4;  // 6.798 / 6.4 = 1.062
  EXPECT_EQ(evaluate(committedClaim(), rows).verdict, ClaimVerdict::kFails);
}

}  // namespace
}  // namespace smoothbench
