// Every claim on every scenario of a result set, and per claim and corpus family (scenarioFamily)
// the count where it holds with a 95 % Wilson interval and the first scenarios where it fails.
// Deterministic: claims in definition order, scenarios and families in name order; result rows
// with the same (scenario, solver, params) count once (the first).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/claims/claim_evaluation.hpp"
#include "bench/claims/wilson_interval.hpp"
#include "bench/results/results.hpp"

namespace smoothbench {

/// How many failing scenarios a family summary names.
inline constexpr std::size_t kClaimFailuresNamed = 5;

struct ScenarioClaimEvaluation {
  std::string claim;  // ClaimDefinition::id
  std::string scenario;
  std::string family;
  ClaimEvaluation evaluation;
};

struct ClaimFamilySummary {
  std::string family;
  long holds = 0;
  long fails = 0;
  long not_applicable = 0;
  long n() const { return holds + fails; }     // scenarios where the claim was decided
  std::optional<double> fraction() const;      // holds / n; empty when n = 0
  std::optional<ProportionInterval> interval;  // Wilson 95 % of holds / n; empty when n = 0
  std::vector<std::string> first_failures;     // up to kClaimFailuresNamed, in name order
};

struct ClaimSummary {
  const ClaimDefinition* claim = nullptr;
  std::vector<ClaimFamilySummary> families;  // every family of the result set, name order
};

struct ClaimsEvaluation {
  std::vector<ScenarioClaimEvaluation> evaluations;  // claim order, then scenario name order
  std::vector<ClaimSummary> summaries;               // claim order
};

/// `claims` must outlive the result (summaries point into it).
ClaimsEvaluation evaluateClaims(const std::vector<ClaimDefinition>& claims,
                                const std::vector<ResultRow>& rows);

}  // namespace smoothbench
