// Evaluating a claim (bench/claims/claim_definition.hpp) on the result rows of one scenario.
//
// Each predicate is checked on every pair of distinct rows (one matching `a`, one matching `b`;
// maximum_near_end on every row matching `a`). A pair counts only when both rows have status ok
// and the metric is a number on both (±inf allowed for compare: +inf is greater than any finite
// value; a ratio needs finite values and b > 0); other pairs are skipped and said so. A predicate
// holds when at least one pair counts and every counted pair satisfies it; it is not applicable
// when no row matches a selector or no pair counts. A claim holds when all its predicates hold,
// fails when one fails (and none is not applicable), else it is not applicable.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/results/results.hpp"

namespace smoothbench {

enum class ClaimVerdict { kHolds, kFails, kNotApplicable };

std::string_view claimVerdictName(ClaimVerdict verdict);  // "holds", "fails", "not_applicable"

struct ClaimEvaluation {
  ClaimVerdict verdict = ClaimVerdict::kNotApplicable;
  /// The numbers that decided it, one clause per predicate joined by "; ": every counted pair
  /// (failing pairs first), e.g. "length: composite w1=1;w2=0 6.14 < composite w1=0;w2=1 6.82".
  std::string detail;
};

/// Whether `row` matches `selector` (solver, params conditions, setting); status is not checked.
bool selectorMatches(const RowSelector& selector, const ResultRow& row);

/// The claim on `rows`, which should be the rows of one scenario. A claim with `needs` is not
/// applicable with detail "not evaluated: needs ...".
ClaimEvaluation evaluateClaim(const ClaimDefinition& claim,
                              const std::vector<const ResultRow*>& rows);

/// Family of a scenario for the claims summary: the name before a generated index
/// ("random-2d-s1-0007" -> "random-2d", generateScenario's "<family>-s<seed>-<digits>"), else
/// "corpus" for hand-written scenarios.
std::string scenarioFamily(std::string_view scenario);

}  // namespace smoothbench
