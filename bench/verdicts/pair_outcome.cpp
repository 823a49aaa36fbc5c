#include "bench/verdicts/pair_outcome.hpp"

#include <algorithm>
#include <cmath>

#include "bench/results/feasibility.hpp"

namespace smoothbench {

std::string_view pairOutcomeName(PairOutcome outcome) {
  switch (outcome) {
    case PairOutcome::kWin:
      return "win";
    case PairOutcome::kLoss:
      return "loss";
    case PairOutcome::kTie:
      return "tie";
    case PairOutcome::kReferenceFailed:
      return "reference_failed";
    case PairOutcome::kBaselineFailed:
      return "baseline_failed";
    case PairOutcome::kBothFailed:
      return "both_failed";
    case PairOutcome::kNotApplicable:
      return "not_applicable";
    case PairOutcome::kNotComparable:
      return "not_comparable";
  }
  return "";
}

bool tiedValues(double a, double b) {
  if (a == b) return true;  // equal infinities too
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= kTieRelative * std::max({1.0, std::abs(a), std::abs(b)});
}

PairOutcome comparePair(const ResultRow& reference, const ResultRow& baseline,
                        std::string_view metric) {
  if (reference.status == "unsupported" || baseline.status == "unsupported") {
    return PairOutcome::kNotApplicable;
  }
  const bool reference_ok = isFeasible(reference), baseline_ok = isFeasible(baseline);
  if (!reference_ok && !baseline_ok) return PairOutcome::kBothFailed;
  if (!reference_ok) return PairOutcome::kReferenceFailed;
  if (!baseline_ok) return PairOutcome::kBaselineFailed;
  const auto a = comparableValue(reference, metric), b = comparableValue(baseline, metric);
  if (!a || !b) return PairOutcome::kNotComparable;
  if (tiedValues(*a, *b)) return PairOutcome::kTie;
  return *a < *b ? PairOutcome::kWin : PairOutcome::kLoss;
}

}  // namespace smoothbench
