// Regression mode: what changed between two result sets (`smoothbench compare OLD NEW`).
//
// Rows are matched by (scenario, solver, params). For matched rows:
//  - status: any change is listed; ok → not ok is a regression; the row's other columns are not
//    compared then;
//  - by default, when both are ok, the quality metrics kComparedMetrics are compared; with
//    all_columns, every column of the schema except the key and the timing columns, whatever the
//    status (columns that either file lacks, see ResultSet::missing_columns, are skipped);
//  - numbers: a value changes when |new − old| > tolerance·max(|old|, |new|) and |new − old| >
//    kAbsoluteFloor (so round-off around zero, e.g. the curvature of a straight line, is not a
//    change); NaN equals NaN; a value that appears, disappears, becomes NaN or stops being NaN is
//    a change. Text: equal, except that numbers inside it are compared as numbers. Every change is
//    a regression (the reference is what the code is expected to reproduce);
//  - timing only with a time tolerance: time_median_us more than (1 + time_tolerance)·old is a
//    regression ("slower"); faster than old/(1 + time_tolerance) is listed, not a regression.
// A row of OLD missing from NEW is a regression; a row only in NEW is listed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/results/results.hpp"

namespace smoothbench {

inline const std::vector<std::string> kComparedMetrics = {
    "length", "max_curvature", "bending_energy", "e1", "e2", "e3"};
inline constexpr double kAbsoluteFloor = 1e-12;

struct CompareOptions {
  double tolerance = 1e-6;               // relative, on numbers
  std::optional<double> time_tolerance;  // relative, on time_median_us; empty: timing ignored
  bool all_columns = false;              // every non-timing column, not only kComparedMetrics
};

struct ResultChange {
  std::string scenario, solver, params;
  std::string what;       // a column name, "status", "row", or a report file and place
  std::string old_value;  // as text; "" when absent
  std::string new_value;
  std::string detail;  // e.g. "relative change 3.1e-05", "missing in NEW"
  bool regression = false;
};

struct Comparison {
  std::size_t rows_compared = 0;
  std::vector<ResultChange> changes;
  std::vector<std::string> notes;  // header differences (corpus version, revision, ...)
  // Timing agreement, informational (never a regression): matched rows timed with a 95 %
  // interval of the median on both sides, and how many of them have each median inside the
  // other side's interval.
  std::size_t rows_with_intervals = 0;
  std::size_t rows_with_intervals_agreeing = 0;
  bool hasRegression() const;
};

Comparison compareResults(const ResultSet& old_results, const ResultSet& new_results,
                          const CompareOptions& options);

/// Relative size of the change from a to b under the rules above, or empty when they count as
/// equal; +inf when a value appeared, disappeared or one of them is not finite.
std::optional<double> relativeChange(const std::optional<double>& a, const std::optional<double>& b,
                                     double tolerance);

/// How numbers inside text are compared.
enum class NumberText {
  kExact,                  // written in full (round-trip) precision: within the tolerance
  kFourSignificantDigits,  // rounded to 4 significant digits (report.md): also within half a unit
                           // of the last digit of each, since values within the tolerance may
                           // round apart
};
/// True when `a` and `b` are the same text apart from numbers that agree within `tolerance`.
bool sameTextWithinTolerance(std::string_view a, std::string_view b, double tolerance,
                             NumberText numbers = NumberText::kExact);

/// A readable, aligned table of the changes plus a summary line.
std::string formatComparison(const Comparison& comparison);

}  // namespace smoothbench
