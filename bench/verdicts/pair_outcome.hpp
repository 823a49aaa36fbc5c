// The outcome of comparing a reference row with a baseline row on one metric, on one problem
// instance: exactly one of
//   not_applicable    either side is `unsupported` (the solver does not take such problems);
//   both_failed       neither side is feasible (bench/results/feasibility.hpp: failed,
//                     colliding, constraint-violating, inaccurately measured);
//   reference_failed  only the reference is not feasible;
//   baseline_failed   only the baseline is not feasible;
//   not_comparable    both feasible, but one does not define the metric (a kinked polyline's
//                     κmax or ∫κ²ds) or has no value (a time of a row that was not timed);
//   win / loss / tie  both feasible and defined: the reference's value is smaller (better) than
//                     the baseline's by more than kTieRelative · max(1, |a|, |b|) / larger / equal
//                     within that.
// A failure always outranks comparability: a feasible kinked polyline against a failed row is
// `baseline_failed` (or `reference_failed`), not `not_comparable`.
#pragma once

#include <string_view>

#include "bench/results/results.hpp"

namespace smoothbench {

/// Relative tolerance of a tie (and of equal values in a ranking).
inline constexpr double kTieRelative = 1e-6;

enum class PairOutcome {
  kWin,
  kLoss,
  kTie,
  kReferenceFailed,
  kBaselineFailed,
  kBothFailed,
  kNotApplicable,
  kNotComparable,
};

/// Every outcome, in the order above (the order of the report's columns).
inline constexpr PairOutcome kPairOutcomes[] = {PairOutcome::kWin,
                                                PairOutcome::kLoss,
                                                PairOutcome::kTie,
                                                PairOutcome::kReferenceFailed,
                                                PairOutcome::kBaselineFailed,
                                                PairOutcome::kBothFailed,
                                                PairOutcome::kNotApplicable,
                                                PairOutcome::kNotComparable};

/// "win", "loss", "tie", "reference_failed", "baseline_failed", "both_failed",
/// "not_applicable", "not_comparable".
std::string_view pairOutcomeName(PairOutcome outcome);

/// a and b equal within the tie tolerance.
bool tiedValues(double a, double b);

/// The outcome for the reference row against the baseline row on `metric` (see above).
PairOutcome comparePair(const ResultRow& reference, const ResultRow& baseline,
                        std::string_view metric);

}  // namespace smoothbench
