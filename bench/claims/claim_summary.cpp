#include "bench/claims/claim_summary.hpp"

#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace smoothbench {

std::optional<double> ClaimFamilySummary::fraction() const {
  if (n() == 0) return std::nullopt;
  return static_cast<double>(holds) / static_cast<double>(n());
}

ClaimsEvaluation evaluateClaims(const std::vector<ClaimDefinition>& claims,
                                const std::vector<ResultRow>& rows) {
  // Unique rows by (instance, solver, params), grouped by problem instance in name order: a
  // scenario, or one trial of a planned scenario ("<name> trial <t>", of the scenario's family).
  std::map<std::pair<std::string, std::optional<int>>, std::vector<const ResultRow*>> by_instance;
  std::set<std::tuple<std::string, std::optional<int>, std::string, std::string>> seen;
  for (const auto& row : rows) {
    if (seen.insert({row.scenario, row.trial, row.solver, row.params}).second) {
      by_instance[{row.scenario, row.trial}].push_back(&row);
    }
  }
  std::vector<std::pair<std::string, std::vector<const ResultRow*>>> by_scenario;
  std::set<std::string> families;
  for (auto& [key, instance_rows] : by_instance) {
    families.insert(scenarioFamily(key.first));
    by_scenario.emplace_back(
        key.second ? key.first + " trial " + std::to_string(*key.second) : key.first,
        std::move(instance_rows));
  }

  ClaimsEvaluation out;
  for (const auto& claim : claims) {
    std::map<std::string, ClaimFamilySummary> summaries;
    for (const auto& family : families) summaries[family].family = family;
    for (const auto& [scenario, scenario_rows] : by_scenario) {
      const std::string name = scenario_rows.front()->scenario;
      ScenarioClaimEvaluation evaluation{claim.id, scenario, scenarioFamily(name),
                                         evaluateClaim(claim, scenario_rows)};
      ClaimFamilySummary& summary = summaries[evaluation.family];
      switch (evaluation.evaluation.verdict) {
        case ClaimVerdict::kHolds:
          ++summary.holds;
          break;
        case ClaimVerdict::kFails:
          ++summary.fails;
          if (summary.first_failures.size() < kClaimFailuresNamed) {
            summary.first_failures.push_back(scenario);
          }
          break;
        case ClaimVerdict::kNotApplicable:
          ++summary.not_applicable;
          break;
      }
      out.evaluations.push_back(std::move(evaluation));
    }
    ClaimSummary claim_summary{&claim, {}};
    for (auto& [family, summary] : summaries) {
      summary.interval = wilsonInterval(summary.holds, summary.n());
      claim_summary.families.push_back(std::move(summary));
    }
    out.summaries.push_back(std::move(claim_summary));
  }
  return out;
}

}  // namespace smoothbench
