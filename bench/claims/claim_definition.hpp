// Claims of the paper as data (data/claims.json, format in data/README.md, "Claims"): each claim
// is a named conjunction of predicates over the result rows of one scenario, with the paper's
// words and section beside it. The predicates are a fixed set of kinds parametrized by the file,
// not an expression language:
//
//   compare           metric M of every row matching `a` against every row matching `b`:
//                     relation "less" (a < b) or "greater" (a > b), by more than `tolerance`
//                     relative to max(|a|, |b|) (a tie does not hold);
//   ratio             metric M of `a` divided by metric M of `b`: relation "at_least" (≥ bound),
//                     "at_most" (≤ bound) or "within" (|a/b − 1| ≤ bound);
//   maximum_near_end  max_curvature_t of every row matching `a` lies within `within` of an end of
//                     the parameter range [0, segments] (one curve: t ≤ within or t ≥ 1 − within).
//   shape_sensitivity the rows matching `a` (one Bézier curve each, params w1 and w2 with w2 > 0,
//                     paths from results.json) ordered by r = w1/w2: the control-point
//                     displacement per unit of r (max_k |p_k(r_{i+1}) − p_k(r_i)| / (r_{i+1} −
//                     r_i)) is smaller on the first interval (r near 0) than on the last (largest
//                     r); needs three distinct ratios.
//   bound             metric M, or the solver's numeric diagnostic D (results.json only), of
//                     every row matching `a` against a fixed `bound`: relation "at_least" (≥) or
//                     "at_most" (≤); the detail names each row's degree (e.g. the composite
//                     rcond, whose fall with the degree is the point of claim well-conditioned).
//
// A row selector names a solver (or several) and conditions on the row's params: a number (equal),
// {"above": x} (> x) or {"below": x} (< x); params it does not name are free. It can also name the
// table row label the result came from ("setting").
//
// A compare or ratio predicate may pair its rows ("pair"): {"a_metric": M, "b_param": P} (or
// {"a_param": P, "b_metric": M}) keeps only the pairs where the parameter P of the b row (a row)
// equals the metric M of the other row to a relative 1e-9; the rows a table derives from another
// row's result (data/tables: "kappa_max" from "max_curvature", transform identity) are so paired
// with the row they came from. The parameter is written in round-trip form, so in practice the
// two are equal exactly. Rows that pair with nothing are not pairs at all (neither counted nor
// skipped).
//
// A claim with "needs" is not evaluated (its data does not exist yet): the report shows "not
// evaluated: needs ..." and never counts it as holding.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/expected.hpp"

namespace smoothbench {

/// Pairing of a compare/ratio predicate's rows by a derived parameter (see above).
struct RowPairing {
  std::string param;        // parameter name, e.g. "kappa_max"
  bool param_on_a = false;  // the parameter is on the a row (else on the b row)
  std::string metric;       // numeric result column of the other row, e.g. "max_curvature"
};

struct ParamCondition {
  std::optional<double> equals;
  std::optional<double> above;  // strictly greater than
  std::optional<double> below;  // strictly less than
};

struct RowSelector {
  std::vector<std::string> solvers;  // one or more solver names
  std::map<std::string, ParamCondition> params;
  std::string setting;  // "" = any; else the row's setting (table row label) must equal it
};

enum class PredicateKind { kCompare, kRatio, kMaximumNearEnd, kShapeSensitivity, kBound };

struct ClaimPredicate {
  PredicateKind kind = PredicateKind::kCompare;
  std::string metric;    // compare, ratio, bound (without diagnostic): a numeric result column
  RowSelector a, b;      // maximum_near_end uses `a` only
  std::string relation;  // compare: less, greater; ratio: at_least, at_most, within
  /// compare, ratio: only the pairs it allows count (none: every pair of rows).
  std::optional<RowPairing> pair;
  double tolerance = 0;  // compare: relative tolerance, >= 0
  double bound = 0;      // ratio: the bound, > 0 (within: >= 0); bound: any finite number
  double within = 0;     // maximum_near_end: distance to an end in parameter units, in [0, 0.5]
  /// bound: the name of a numeric diagnostic read instead of `metric` ("" = read `metric`).
  std::string diagnostic;
};

struct ClaimDefinition {
  std::string id;           // unique, [a-z0-9-]
  std::string paper_words;  // the paper's sentence (or our paraphrase, marked as such)
  std::string section;      // where in the paper, e.g. "7 (1)"
  std::string notes;        // how the claim is read here
  std::string needs;        // non-empty: not evaluated, this says what data is missing
  std::vector<ClaimPredicate> predicates;  // all must hold; empty only with `needs`
  /// True when a predicate reads a timing column: its verdicts depend on the machine and load,
  /// and a run without timing has none.
  bool depends_on_timing = false;
};

/// Parses a claims document {"claims": [...]}; messages name the source, the field, the value
/// and the rule (unknown keys, unknown kinds and relations, non-numeric metrics, duplicate ids).
Expected<std::vector<ClaimDefinition>> parseClaimDefinitions(std::string_view json_text,
                                                             const std::string& source);
/// Reads and parses `file`.
Expected<std::vector<ClaimDefinition>> loadClaimDefinitions(const std::filesystem::path& file);

/// "compare", "ratio", "maximum_near_end", "shape_sensitivity", "bound".
std::string_view predicateKindName(PredicateKind kind);
/// A selector as text, e.g. "composite w1=0;w2=1" or "exact-bending|exact-length".
std::string selectorText(const RowSelector& selector);

}  // namespace smoothbench
