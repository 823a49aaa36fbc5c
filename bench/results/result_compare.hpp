// Regression mode: what changed between two result sets (`smoothbench compare OLD NEW`).
//
// Rows are matched by (scenario, solver, params). For matched rows:
//  - status: any change is listed; ok → not ok is a regression;
//  - when both are ok, the quality metrics kComparedMetrics are compared: a value changes when
//    |new − old| > tolerance·max(|old|, |new|) and |new − old| > kAbsoluteFloor (so round-off
//    around zero, e.g. the curvature of a straight line, is not a change); NaN equals NaN, a value
//    that appears or disappears is a change. Every metric change is a regression (the reference is
//    what the code is expected to reproduce);
//  - timing only with a time tolerance: time_median_us more than (1 + time_tolerance)·old is a
//    regression ("slower"); faster than old/(1 + time_tolerance) is listed, not a regression.
// A row of OLD missing from NEW is a regression; a row only in NEW is listed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/results/results.hpp"

namespace smoothbench {

inline const std::vector<std::string> kComparedMetrics = {
    "length", "max_curvature", "bending_energy", "e1", "e2", "e3"};
inline constexpr double kAbsoluteFloor = 1e-12;

struct CompareOptions {
  double tolerance = 1e-6;               // relative, on kComparedMetrics
  std::optional<double> time_tolerance;  // relative, on time_median_us; empty: timing ignored
};

struct ResultChange {
  std::string scenario, solver, params;
  std::string what;       // a column name, "status", or "row"
  std::string old_value;  // as text; "" when absent
  std::string new_value;
  std::string detail;  // e.g. "relative change 3.1e-05", "missing in NEW"
  bool regression = false;
};

struct Comparison {
  std::size_t rows_compared = 0;
  std::vector<ResultChange> changes;
  std::vector<std::string> notes;  // header differences (corpus version, revision, ...)
  bool hasRegression() const;
};

Comparison compareResults(const ResultSet& old_results, const ResultSet& new_results,
                          const CompareOptions& options);

/// A readable, aligned table of the changes plus a summary line.
std::string formatComparison(const Comparison& comparison);

}  // namespace smoothbench
