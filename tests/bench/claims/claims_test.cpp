// The claims stage (bench/claims) and the report's claims section: the Wilson interval against
// published values, each predicate kind on hand-made rows where it holds, fails and does not
// apply, the claims file's validation, families, summaries and deterministic output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/claims/claim_evaluation.hpp"
#include "bench/claims/claim_summary.hpp"
#include "bench/claims/wilson_interval.hpp"
#include "bench/report/claims_section.hpp"
#include "bench/report/reporter.hpp"

namespace smoothbench {
namespace {

// --- Wilson score interval -------------------------------------------------------------------

// Newcombe (1998), "Two-sided confidence intervals for the single proportion", Stat. Med. 17,
// Table I, method 3 (score interval without continuity correction), given to 4 decimals.
TEST(WilsonInterval, MatchesNewcombesPublishedValues) {
  struct Case {
    long successes, trials;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const auto interval = wilsonInterval(c.successes, c.trials);
    ASSERT_TRUE(interval.has_value());
    EXPECT_NEAR(interval->low, c.low, 5e-5) << c.successes << "/" << c.trials;
    EXPECT_NEAR(interval->high, c.high, 5e-5) << c.successes << "/" << c.trials;
  }
}

// At 0 and n successes the interval has a closed form: [0, z²/(n + z²)] and [n/(n + z²), 1].
TEST(WilsonInterval, ClosedFormsAtTheEnds) {
  const double z2 = kWilsonZ95 * kWilsonZ95;
  for (long n : {1L, 10L, 1000L}) {
    const auto none = wilsonInterval(0, n);
    const auto all = wilsonInterval(n, n);
    ASSERT_TRUE(none && all);
    EXPECT_EQ(none->low, 0.0);
    EXPECT_NEAR(none->high, z2 / (n + z2), 1e-15);
    EXPECT_NEAR(all->low, n / (n + z2), 1e-15);
    EXPECT_EQ(all->high, 1.0);
  }
  // 5/10: symmetric about 1/2, half width z/(1 + z²/n)·√(1/(4n) + z²/(4n²)).
  const auto half = wilsonInterval(5, 10);
  ASSERT_TRUE(half);
  const double width = kWilsonZ95 / (1 + z2 / 10) * std::sqrt(0.025 + z2 / 400);
  EXPECT_NEAR(half->low, 0.5 - width, 1e-15);
  EXPECT_NEAR(half->high, 0.5 + width, 1e-15);
}

TEST(WilsonInterval, NoIntervalWithoutTrials) {
  EXPECT_FALSE(wilsonInterval(0, 0));
  EXPECT_FALSE(wilsonInterval(3, 2));
  EXPECT_FALSE(wilsonInterval(-1, 2));
}

// --- hand-made rows ---------------------------------------------------------------------------

ResultRow row(const std::string& scenario, const std::string& solver, const std::string& params,
              double length, double max_curvature, double max_curvature_t = 0.5,
              std::optional<double> time_us = std::nullopt) {
  ResultRow r;
  r.scenario = scenario;
  r.solver = solver;
  r.params = params;
  r.status = "ok";
  r.metrics = PathMetrics{};
  r.metrics->length = length;
  r.metrics->max_curvature = max_curvature;
  r.metrics->max_curvature_t = max_curvature_t;
  r.time_median_us = time_us;
  return r;
}

std::vector<const ResultRow*> pointers(const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> out;
  for (const auto& r : rows) out.push_back(&r);
  return out;
}

ClaimDefinition claimFrom(const std::string& predicates_json) {
  const std::string text =
      R"({"claims": [{"id": "c", "paper_words": "w", "section": "s", "predicates": )" +
      predicates_json + "}]}";
  auto claims = parseClaimDefinitions(text, "test");
  EXPECT_TRUE(claims) << (claims ? "" : claims.error());
  return claims ? claims->front() : ClaimDefinition{};
}

ClaimVerdict verdict(const ClaimDefinition& claim, const std::vector<ResultRow>& rows) {
  return evaluateClaim(claim, pointers(rows)).verdict;
}

const std::string kE1 = R"({"solver": "composite", "params": {"w1": 1, "w2": 0}})";
const std::string kE2 = R"({"solver": "composite", "params": {"w1": 0, "w2": 1}})";

TEST(ClaimPredicates, CompareHoldsFailsAndTies) {
  const auto shorter = claimFrom(R"([{"kind": "compare", "metric": "length", "relation": "less",
      "tolerance": 1e-6, "a": )" +
                                 kE1 + R"(, "b": )" + kE2 + "}]");
  EXPECT_EQ(verdict(shorter, {row("s", "composite", "w1=1;w2=0", 6.0, 2.0),
                              row("s", "composite", "w1=0;w2=1", 6.5, 1.0)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(shorter, {row("s", "composite", "w1=1;w2=0", 6.6, 2.0),
                              row("s", "composite", "w1=0;w2=1", 6.5, 1.0)}),
            ClaimVerdict::kFails);
  // Within the relative tolerance is a tie, and a tie does not hold.
  EXPECT_EQ(verdict(shorter, {row("s", "composite", "w1=1;w2=0", 6.5 * (1 - 1e-7), 2.0),
                              row("s", "composite", "w1=0;w2=1", 6.5, 1.0)}),
            ClaimVerdict::kFails);
  const auto sharper = claimFrom(R"([{"kind": "compare", "metric": "max_curvature",
      "relation": "greater", "a": )" +
                                 kE1 + R"(, "b": )" + kE2 + "}]");
  EXPECT_EQ(verdict(sharper, {row("s", "composite", "w1=1;w2=0", 6.0, 2.0),
                              row("s", "composite", "w1=0;w2=1", 6.5, 1.0)}),
            ClaimVerdict::kHolds);
  // +inf (a cusp) is greater than any finite peak.
  EXPECT_EQ(verdict(sharper, {row("s", "composite", "w1=1;w2=0", 6.0, INFINITY),
                              row("s", "composite", "w1=0;w2=1", 6.5, 1.0)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(sharper, {row("s", "composite", "w1=1;w2=0", 6.0, 1.0),
                              row("s", "composite", "w1=0;w2=1", 6.5, INFINITY)}),
            ClaimVerdict::kFails);
}

TEST(ClaimPredicates, NotApplicableWhenRowsAreMissingOrNotOk) {
  const auto shorter = claimFrom(R"([{"kind": "compare", "metric": "length", "relation": "less",
      "a": )" + kE1 + R"(, "b": )" +
                                 kE2 + "}]");
  const auto missing = evaluateClaim(shorter, pointers({row("s", "composite", "w1=1;w2=0", 6, 2)}));
  EXPECT_EQ(missing.verdict, ClaimVerdict::kNotApplicable);
  EXPECT_NE(missing.detail.find("no row composite w1=0;w2=1"), std::string::npos) << missing.detail;
  std::vector<ResultRow> rows = {row("s", "composite", "w1=1;w2=0", 6.0, 2.0),
                                 row("s", "composite", "w1=0;w2=1", 6.5, 1.0)};
  rows[1].status = "not_converged";
  EXPECT_EQ(verdict(shorter, rows), ClaimVerdict::kNotApplicable);
  rows[1].status = "ok";
  rows[1].metrics->length = std::nan("");
  EXPECT_EQ(verdict(shorter, rows), ClaimVerdict::kNotApplicable);
}

TEST(ClaimPredicates, EveryCountedPairMustHold) {
  // w1 > 0 against w1 = 0: two settings shorter holds, one longer fails the claim.
  const auto shortens = claimFrom(R"([{"kind": "compare", "metric": "length", "relation": "less",
      "a": {"solver": "composite", "params": {"w1": {"above": 0}}}, "b": )" +
                                  kE2 + "}]");
  std::vector<ResultRow> rows = {row("s", "composite", "w1=1;w2=0", 6.0, 2.0),
                                 row("s", "composite", "w1=0.5;w2=0.5", 6.2, 1.5),
                                 row("s", "composite", "w1=0;w2=1", 6.5, 1.0)};
  const auto holds = evaluateClaim(shortens, pointers(rows));
  EXPECT_EQ(holds.verdict, ClaimVerdict::kHolds);
  EXPECT_NE(holds.detail.find("composite w1=0.5;w2=0.5 6.2 < composite w1=0;w2=1 6.5"),
            std::string::npos)
      << holds.detail;
  rows[1].metrics->length = 6.7;
  const auto fails = evaluateClaim(shortens, pointers(rows));
  EXPECT_EQ(fails.verdict, ClaimVerdict::kFails);
  // The failing pair comes first in the detail.
  EXPECT_EQ(fails.detail.rfind("length: composite w1=0.5;w2=0.5 6.7", 0), 0u) << fails.detail;
  // A failed pair partner is skipped, not counted: the remaining pair decides.
  rows[1].status = "error";
  EXPECT_EQ(verdict(shortens, rows), ClaimVerdict::kHolds);
}

TEST(ClaimPredicates, RatioAtLeastAtMostWithin) {
  const auto faster = claimFrom(R"([{"kind": "ratio", "metric": "time_median_us",
      "relation": "at_least", "bound": 1000,
      "a": {"solver": ["exact-bending", "exact-length"]}, "b": {"solver": "composite"}}])");
  EXPECT_TRUE(faster.depends_on_timing);
  std::vector<ResultRow> rows = {row("s", "composite", "w1=1;w2=0", 6, 2, 0.5, 0.5),
                                 row("s", "exact-bending", "", 6, 1, 0.5, 600.0),
                                 row("s", "exact-length", "", 6, 9, 0.5, 20000.0)};
  EXPECT_EQ(verdict(faster, rows), ClaimVerdict::kHolds);  // 1200× and 40000×
  rows[1].time_median_us = 400.0;                          // 800×
  EXPECT_EQ(verdict(faster, rows), ClaimVerdict::kFails);
  for (auto& r : rows) r.time_median_us.reset();  // a run without timing
  EXPECT_EQ(verdict(faster, rows), ClaimVerdict::kNotApplicable);

  const auto within = claimFrom(R"([{"kind": "ratio", "metric": "length", "relation": "within",
      "bound": 0.01, "a": )" + kE1 +
                                R"(, "b": {"solver": "exact-length"}}])");
  EXPECT_FALSE(within.depends_on_timing);
  EXPECT_EQ(verdict(within, {row("s", "composite", "w1=1;w2=0", 6.05, 1),
                             row("s", "exact-length", "", 6.0, 9)}),
            ClaimVerdict::kHolds);  // 1.00833
  EXPECT_EQ(verdict(within, {row("s", "composite", "w1=1;w2=0", 6.07, 1),
                             row("s", "exact-length", "", 6.0, 9)}),
            ClaimVerdict::kFails);  // 1.01167
  const auto at_most = claimFrom(R"([{"kind": "ratio", "metric": "length", "relation": "at_most",
      "bound": 1.05, "a": )" + kE1 +
                                 R"(, "b": {"solver": "exact-length"}}])");
  EXPECT_EQ(verdict(at_most, {row("s", "composite", "w1=1;w2=0", 6.2, 1),
                              row("s", "exact-length", "", 6.0, 9)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(at_most, {row("s", "composite", "w1=1;w2=0", 6.4, 1),
                              row("s", "exact-length", "", 6.0, 9)}),
            ClaimVerdict::kFails);
}

TEST(ClaimPredicates, MaximumNearAnEnd) {
  const auto near_end =
      claimFrom(R"([{"kind": "maximum_near_end", "within": 0.1, "a": )" + kE1 + "}]");
  EXPECT_EQ(verdict(near_end, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.95)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(near_end, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.03)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(near_end, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.5)}),
            ClaimVerdict::kFails);
  // A path of 3 segments has t in [0, 3]: t = 0.95 is in the middle of it.
  ResultRow chain = row("s", "composite", "w1=1;w2=0", 6, 2, 0.95);
  chain.path.segments.resize(3);
  EXPECT_EQ(verdict(near_end, {chain}), ClaimVerdict::kFails);
  chain.metrics->max_curvature_t = 2.95;
  EXPECT_EQ(verdict(near_end, {chain}), ClaimVerdict::kHolds);
}

// A composite row of the given degree with the diagnostic rcond (claim (5), well-conditioned).
ResultRow conditionedRow(const std::string& params, int degree, double rcond) {
  ResultRow r = row("s", "composite", params, 6.0, 1.0);
  r.degree = degree;
  r.diagnostics.set("rcond", rcond);
  return r;
}

TEST(ClaimPredicates, BoundOnADiagnosticHoldsFailsAndNamesTheDegree) {
  const auto claim = claimFrom(R"([{"kind": "bound", "diagnostic": "rcond",
      "relation": "at_least", "bound": 1e-8, "a": {"solver": "composite"}}])");
  EXPECT_FALSE(claim.depends_on_timing);
  std::vector<ResultRow> rows = {conditionedRow("w1=1;w2=0", 7, 1.8e-2),
                                 conditionedRow("w1=0;w2=1", 7, 5.9e-2)};
  const auto holds = evaluateClaim(claim, pointers(rows));
  EXPECT_EQ(holds.verdict, ClaimVerdict::kHolds) << holds.detail;
  EXPECT_NE(holds.detail.find("rcond: composite w1=1;w2=0 (degree 7) 0.018 >= 1e-08 (holds)"),
            std::string::npos)
      << holds.detail;
  // One setting below the bound fails the claim, and its clause comes first with its degree.
  rows.push_back(conditionedRow("w1=0.5;w2=0.5", 19, 8.5e-9));
  const auto fails = evaluateClaim(claim, pointers(rows));
  EXPECT_EQ(fails.verdict, ClaimVerdict::kFails);
  EXPECT_EQ(fails.detail.rfind("rcond: composite w1=0.5;w2=0.5 (degree 19) 8.5e-09 < 1e-08 "
                               "(fails)",
                               0),
            0u)
      << fails.detail;
  // Exactly at the bound holds (at_least is >=); at_most is the mirror image.
  EXPECT_EQ(verdict(claim, {conditionedRow("w1=1;w2=0", 18, 1e-8)}), ClaimVerdict::kHolds);
  const auto at_most = claimFrom(R"([{"kind": "bound", "diagnostic": "rcond",
      "relation": "at_most", "bound": 1e-3, "a": {"solver": "composite"}}])");
  EXPECT_EQ(verdict(at_most, {conditionedRow("w1=1;w2=0", 10, 2.4e-4)}), ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(at_most, {conditionedRow("w1=1;w2=0", 6, 6.4e-2)}), ClaimVerdict::kFails);
  // A row without the diagnostic (a chain; rows from results.csv) or not ok is skipped: with no
  // row left the claim is not applicable, never holding.
  ResultRow chain = row("s", "composite", "w1=1;w2=0", 6.0, 1.0);
  EXPECT_EQ(verdict(claim, {chain}), ClaimVerdict::kNotApplicable);
  ResultRow failed = conditionedRow("w1=1;w2=0", 7, 1e-20);
  failed.status = "singular";
  EXPECT_EQ(verdict(claim, {failed}), ClaimVerdict::kNotApplicable);
  EXPECT_EQ(verdict(claim, {failed, conditionedRow("w1=0;w2=1", 7, 5.9e-2)}), ClaimVerdict::kHolds);
  // A text diagnostic is not a number; an integer one is.
  ResultRow text = row("s", "composite", "w1=1;w2=0", 6.0, 1.0);
  text.diagnostics.set("rcond", std::string("n/a"));
  EXPECT_EQ(verdict(claim, {text}), ClaimVerdict::kNotApplicable);
  ResultRow integer = row("s", "composite", "w1=1;w2=0", 6.0, 1.0);
  integer.diagnostics.set("rcond", std::int64_t{1});
  EXPECT_EQ(verdict(claim, {integer}), ClaimVerdict::kHolds);
}

TEST(ClaimPredicates, BoundOnAMetricColumn) {
  const auto claim = claimFrom(R"([{"kind": "bound", "metric": "max_curvature",
      "relation": "at_most", "bound": 2, "a": {"solver": "composite"}}])");
  EXPECT_EQ(verdict(claim, {row("s", "composite", "w1=1;w2=0", 6, 1.5)}), ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(claim, {row("s", "composite", "w1=1;w2=0", 6, 2.5)}), ClaimVerdict::kFails);
  EXPECT_EQ(verdict(claim, {row("s", "dubins", "", 6, 2.5)}), ClaimVerdict::kNotApplicable);
}

// A composite row whose path is one cubic with control points (0,0), (1, h), (2, h), (3, 0).
ResultRow curveRow(const std::string& params, double h) {
  ResultRow r = row("s", "composite", params, 3.0, 1.0);
  ControlPoints points(4, 2);
  points << 0, 0, 1, h, 2, h, 3, 0;
  r.path.segments.push_back(BezierSegment{BezierCurve(points)});
  return r;
}

TEST(ClaimPredicates, ShapeSensitivityAlongTheWeightRatio) {
  const auto claim = claimFrom(R"([{"kind": "shape_sensitivity", "a": {"solver": "composite"}}])");
  // w1/w2 = 0, 0.5, 1 (and w2 = 0, excluded): displacements 0.05 then 0.2, i.e. 0.1 then 0.4 per
  // unit of ratio: more sensitive at the larger ratio.
  std::vector<ResultRow> rows = {curveRow("w1=0;w2=1", 1.0), curveRow("w1=1;w2=2", 1.05),
                                 curveRow("w1=1;w2=1", 1.25), curveRow("w1=1;w2=0", 9.0)};
  const auto holds = evaluateClaim(claim, pointers(rows));
  EXPECT_EQ(holds.verdict, ClaimVerdict::kHolds) << holds.detail;
  EXPECT_NE(holds.detail.find("0.1 on w1/w2 in [0, 0.5] < 0.4 on [0.5, 1]"), std::string::npos)
      << holds.detail;
  // The same shapes in the other order: most sensitive near 0.
  rows[1] = curveRow("w1=1;w2=2", 1.2);
  EXPECT_EQ(verdict(claim, rows), ClaimVerdict::kFails);
  // Two ratios are not enough; a row not ok does not count.
  rows[2].status = "not_converged";
  EXPECT_EQ(verdict(claim, rows), ClaimVerdict::kNotApplicable);
  // Paths are in results.json only: rows read from results.csv have none.
  for (auto& r : rows) r.path.segments.clear();
  EXPECT_EQ(verdict(claim, rows), ClaimVerdict::kNotApplicable);
}

TEST(ClaimPredicates, AClaimIsTheConjunctionOfItsPredicates) {
  const auto claim = claimFrom(R"([
      {"kind": "compare", "metric": "length", "relation": "less", "a": )" +
                               kE1 + R"(, "b": )" + kE2 + R"(},
      {"kind": "maximum_near_end", "within": 0.1, "a": )" +
                               kE1 + "}]");
  EXPECT_EQ(verdict(claim, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.99),
                            row("s", "composite", "w1=0;w2=1", 7, 1)}),
            ClaimVerdict::kHolds);
  EXPECT_EQ(verdict(claim, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.5),
                            row("s", "composite", "w1=0;w2=1", 7, 1)}),
            ClaimVerdict::kFails);
  // One predicate not applicable makes the claim not applicable, even if another fails.
  EXPECT_EQ(verdict(claim, {row("s", "composite", "w1=1;w2=0", 6, 2, 0.5)}),
            ClaimVerdict::kNotApplicable);
}

TEST(ClaimPredicates, SelectorConditions) {
  RowSelector selector;
  selector.solvers = {"composite"};
  selector.params["w1"].above = 0.0;
  selector.params["w1"].below = 1.0;
  EXPECT_TRUE(selectorMatches(selector, row("s", "composite", "w1=0.5;w2=0.5", 1, 1)));
  EXPECT_FALSE(selectorMatches(selector, row("s", "composite", "w1=1;w2=0", 1, 1)));
  EXPECT_FALSE(selectorMatches(selector, row("s", "composite", "w1=0;w2=1", 1, 1)));
  EXPECT_FALSE(selectorMatches(selector, row("s", "composite", "w2=1", 1, 1)));
  EXPECT_FALSE(selectorMatches(selector, row("s", "dubins", "w1=0.5", 1, 1)));
  selector.params.clear();
  selector.setting = "Frontier";
  ResultRow labelled = row("s", "composite", "", 1, 1);
  EXPECT_FALSE(selectorMatches(selector, labelled));
  labelled.setting = "Frontier";
  EXPECT_TRUE(selectorMatches(selector, labelled));
}

TEST(ClaimDefinitions, NeedsMeansNotEvaluatedNeverHolds) {
  auto claims = parseClaimDefinitions(
      R"({"claims": [{"id": "f", "paper_words": "w", "section": "8", "needs": "frontier rows"}]})",
      "test");
  ASSERT_TRUE(claims) << claims.error();
  const auto evaluation = evaluateClaim(claims->front(), {});
  EXPECT_EQ(evaluation.verdict, ClaimVerdict::kNotApplicable);
  EXPECT_EQ(evaluation.detail, "not evaluated: needs frontier rows");
}

TEST(ClaimDefinitions, BadInputNamesTheFieldAndTheRule) {
  struct Case {
    std::string json, message;
  };
  const std::string head = R"({"claims": [{"id": "c", "paper_words": "w", "section": "s", )";
  for (
      const Case& c : {
          Case{head + R"("predicates": [{"kind": "between"}]}]})", "claims[0].predicates[0].kind"},
          Case{head + R"("predicates": [{"kind": "compare", "metric": "colour", "relation": "less",
                "a": {"solver": "x"}, "b": {"solver": "y"}}]}]})",
               "must be a numeric result column"},
          Case{head + R"("predicates": [{"kind": "compare", "metric": "length", "relation": "near",
                "a": {"solver": "x"}, "b": {"solver": "y"}}]}]})",
               "must be \"less\" or \"greater\""},
          Case{
              head + R"("predicates": [{"kind": "ratio", "metric": "length", "relation": "at_least",
                "bound": 0, "a": {"solver": "x"}, "b": {"solver": "y"}}]}]})",
              "must be > 0"},
          Case{head + R"("predicates": [{"kind": "maximum_near_end", "within": 0.7,
                "a": {"solver": "x"}}]}]})",
               "in [0, 0.5]"},
          Case{head + R"("predicates": []}]})", "must be a non-empty list of predicates"},
          Case{head + R"("predicates": [{"kind": "bound", "relation": "at_least", "bound": 1,
                "a": {"solver": "x"}}]}]})",
               "exactly one of \"metric\" and \"diagnostic\""},
          Case{head + R"("predicates": [{"kind": "bound", "metric": "length",
                "diagnostic": "rcond", "relation": "at_least", "bound": 1,
                "a": {"solver": "x"}}]}]})",
               "exactly one of \"metric\" and \"diagnostic\""},
          Case{head + R"("predicates": [{"kind": "bound", "diagnostic": "rcond",
                "relation": "less", "bound": 1, "a": {"solver": "x"}}]}]})",
               "must be \"at_least\" or \"at_most\""},
          Case{head + R"("predicates": [{"kind": "bound", "diagnostic": "rcond",
                "relation": "at_least", "a": {"solver": "x"}}]}]})",
               "claims[0].predicates[0].bound"},
          Case{head + R"("predicates": [{"kind": "compare", "metric": "length", "relation": "less",
                "a": {"solver": "x", "colour": 1}, "b": {"solver": "y"}}]}]})",
               "unknown key"},
          Case{
              R"({"claims": [{"id": "Bad Id", "paper_words": "w", "section": "s", "needs": "x"}]})",
              "only a-z, 0-9 and -"},
          Case{R"({"claims": [{"id": "a", "paper_words": "w", "section": "s", "needs": "x"},
                               {"id": "a", "paper_words": "w", "section": "s", "needs": "x"}]})",
               "appears twice"},
      }) {
    auto claims = parseClaimDefinitions(c.json, "claims.json");
    ASSERT_FALSE(claims) << c.json;
    EXPECT_NE(claims.error().find(c.message), std::string::npos) << claims.error();
    EXPECT_EQ(claims.error().rfind("claims.json: ", 0), 0u) << claims.error();
  }
}

TEST(ClaimDefinitions, TheCommittedClaimsFileLoads) {
  auto claims =
      loadClaimDefinitions(std::filesystem::path(SMOOTHBENCH_SOURCE_DIR) / "data" / "claims.json");
  ASSERT_TRUE(claims) << claims.error();
  EXPECT_GE(claims->size(), 8u);
  int evaluated = 0, timing = 0;
  for (const auto& claim : *claims) {
    evaluated += claim.needs.empty() ? 1 : 0;
    timing += claim.depends_on_timing ? 1 : 0;
  }
  EXPECT_GE(evaluated, 7);  // claims (1), (2), (3), (4), (5), (6), (7)
  EXPECT_EQ(timing, 1);     // (6)
}

// --- families, summaries, the report section ---------------------------------------------------

TEST(ClaimSummary, FamiliesFromGeneratedNames) {
  EXPECT_EQ(scenarioFamily("random-2d-s1-0007"), "random-2d");
  EXPECT_EQ(scenarioFamily("random-3d-s42-1234"), "random-3d");
  EXPECT_EQ(scenarioFamily("paper-ex1"), "corpus");
  EXPECT_EQ(scenarioFamily("corpus-deg20"), "corpus");
}

std::vector<ResultRow> familyRows() {
  // random-2d: holds on 0000 and 0002, fails on 0001 and 0003; paper-ex1 holds; paper-ex2 has no
  // E2 row (not applicable).
  std::vector<ResultRow> rows;
  const double e2_lengths[] = {7.0, 5.0, 7.0, 5.5};
  for (int i = 0; i < 4; ++i) {
    const std::string name = "random-2d-s1-000" + std::to_string(i);
    rows.push_back(row(name, "composite", "w1=1;w2=0", 6.0, 2.0));
    rows.push_back(row(name, "composite", "w1=0;w2=1", e2_lengths[i], 1.0));
  }
  rows.push_back(row("paper-ex1", "composite", "w1=1;w2=0", 6.0, 2.0));
  rows.push_back(row("paper-ex1", "composite", "w1=0;w2=1", 6.5, 1.0));
  rows.push_back(row("paper-ex2", "composite", "w1=1;w2=0", 6.0, 2.0));
  return rows;
}

std::vector<ClaimDefinition> familyClaims() {
  auto claims = parseClaimDefinitions(
      R"json({"claims": [
        {"id": "shorter", "paper_words": "E1 is shorter", "section": "7 (1)", "predicates": [
          {"kind": "compare", "metric": "length", "relation": "less",
           "a": {"solver": "composite", "params": {"w1": 1, "w2": 0}},
           "b": {"solver": "composite", "params": {"w1": 0, "w2": 1}}}]},
        {"id": "faster", "paper_words": "fast", "section": "8", "predicates": [
          {"kind": "ratio", "metric": "time_median_us", "relation": "at_least", "bound": 1000,
           "a": {"solver": "exact-bending"}, "b": {"solver": "composite"}}]},
        {"id": "frontier", "paper_words": "near the frontier", "section": "8",
         "needs": "frontier rows"}]
})json",
      "test");
  EXPECT_TRUE(claims) << (claims ? "" : claims.error());
  return claims ? *claims : std::vector<ClaimDefinition>{};
}

TEST(ClaimSummary, CountsIntervalsAndFirstFailuresPerFamily) {
  const auto claims = familyClaims();
  const auto rows = familyRows();
  const ClaimsEvaluation evaluated = evaluateClaims(claims, rows);
  ASSERT_EQ(evaluated.summaries.size(), 3u);
  const auto& shorter = evaluated.summaries[0];
  ASSERT_EQ(shorter.families.size(), 2u);
  EXPECT_EQ(shorter.families[0].family, "corpus");
  EXPECT_EQ(shorter.families[0].holds, 1);
  EXPECT_EQ(shorter.families[0].fails, 0);
  EXPECT_EQ(shorter.families[0].not_applicable, 1);
  const auto& random = shorter.families[1];
  EXPECT_EQ(random.family, "random-2d");
  EXPECT_EQ(random.n(), 4);
  EXPECT_EQ(random.holds, 2);
  EXPECT_EQ(random.fraction(), 0.5);
  ASSERT_TRUE(random.interval);
  const auto expected = wilsonInterval(2, 4);
  EXPECT_EQ(random.interval->low, expected->low);
  EXPECT_EQ(random.interval->high, expected->high);
  EXPECT_EQ(random.first_failures,
            (std::vector<std::string>{"random-2d-s1-0001", "random-2d-s1-0003"}));
  // No timing and no exact-bending rows: not applicable everywhere, no interval.
  EXPECT_EQ(evaluated.summaries[1].families[1].n(), 0);
  EXPECT_FALSE(evaluated.summaries[1].families[1].interval);
  EXPECT_EQ(evaluated.summaries[2].families[1].not_applicable, 4);
  EXPECT_EQ(evaluated.evaluations.size(), 3u * 6u);
}

TEST(ClaimsSectionTest, DeterministicAndIndependentOfScenarioOrder) {
  const auto claims = familyClaims();
  auto rows = familyRows();
  const ClaimsSection first = claimsSection(claims, rows);
  const ClaimsSection again = claimsSection(claims, rows);
  std::reverse(rows.begin(), rows.end());
  // Reversing also reverses rows within a scenario; they are distinct settings, so the verdicts
  // and the numbers stay the same.
  const ClaimsSection reversed = claimsSection(claims, rows);
  EXPECT_EQ(first.markdown, again.markdown);
  EXPECT_EQ(first.files, again.files);
  EXPECT_EQ(first.markdown, reversed.markdown);
  EXPECT_EQ(first.files, reversed.files);

  const std::string& md = first.markdown;
  // The body only: the report writes the heading (bench/report/report_sections.hpp).
  EXPECT_EQ(md.rfind("Each claim of data/claims.json", 0), 0u);
  EXPECT_NE(md.find("| shorter | random-2d | 4 | 2 | 0.5 | [" +
                    formatReportNumber(wilsonInterval(2, 4)->low) + ", " +
                    formatReportNumber(wilsonInterval(2, 4)->high) +
                    "] | 0 | `random-2d-s1-0001`, `random-2d-s1-0003` |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| frontier | random-2d | 0 | — | — | — | 4 | not evaluated |"),
            std::string::npos);
  EXPECT_NE(md.find("**Not evaluated: needs frontier rows.**"), std::string::npos);
  EXPECT_NE(md.find("n (time ratio)"), std::string::npos);  // the timing claim's own table
  EXPECT_NE(md.find("| shorter | `random-2d-s1-0001` | length: composite w1=1;w2=0 6 < "
                    "composite w1=0;w2=1 5 (fails) |"),
            std::string::npos)
      << md;
  ASSERT_EQ(first.files.size(), 2u);
  EXPECT_EQ(first.files[0].first, "claims.csv");
  EXPECT_NE(first.files[0].second.find("shorter,7 (1),random-2d,no,yes,4,2,2,0,0.5,"),
            std::string::npos)
      << first.files[0].second;
  EXPECT_NE(first.files[0].second.find("faster,8,corpus,yes,yes,0,0,0,2,,,,"), std::string::npos)
      << first.files[0].second;
  EXPECT_EQ(first.files[1].first, "claim_evaluations.csv");
  EXPECT_NE(first.files[1].second.find("shorter,paper-ex2,corpus,no,not_applicable,"),
            std::string::npos);
}

TEST(ClaimsSectionTest, NoClaimsNoSection) {
  const ClaimsSection section = claimsSection({}, familyRows());
  EXPECT_TRUE(section.markdown.empty());
  EXPECT_TRUE(section.files.empty());
}

}  // namespace
}  // namespace smoothbench
