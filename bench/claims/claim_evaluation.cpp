#include "bench/claims/claim_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>

#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

constexpr std::size_t kMaxClausesShown = 4;

std::string rowText(const ResultRow& row) {
  return row.params.empty() ? row.solver : row.solver + " " + row.params;
}

std::string number(double value) {
  return fmt::format("{:.6g}", value);
}

struct PredicateResult {
  ClaimVerdict verdict = ClaimVerdict::kNotApplicable;
  std::string detail;
};

struct PairOutcome {
  bool holds = false;
  std::string text;
};

// The counted pairs' clauses, failing ones first, at most kMaxClausesShown, plus what was skipped.
PredicateResult conclude(std::vector<PairOutcome> outcomes, int skipped, const std::string& what) {
  PredicateResult result;
  if (outcomes.empty()) {
    result.detail = what + ": no pair with both rows ok and the metric a number";
    if (skipped > 0) result.detail += fmt::format(" ({} skipped)", skipped);
    return result;
  }
  std::stable_partition(outcomes.begin(), outcomes.end(),
                        [](const PairOutcome& outcome) { return !outcome.holds; });
  const bool holds = outcomes.front().holds;
  result.verdict = holds ? ClaimVerdict::kHolds : ClaimVerdict::kFails;
  std::vector<std::string> clauses;
  for (std::size_t i = 0; i < outcomes.size() && i < kMaxClausesShown; ++i) {
    clauses.push_back(outcomes[i].text);
  }
  result.detail = fmt::format("{}", fmt::join(clauses, ", "));
  if (outcomes.size() > kMaxClausesShown) {
    result.detail += fmt::format(" (+{} more pairs)", outcomes.size() - kMaxClausesShown);
  }
  if (skipped > 0) result.detail += fmt::format(" ({} pairs skipped: a row not feasible)", skipped);
  return result;
}

// A claim is decided on feasible rows only (ok and collision-free: bench/results/feasibility.hpp).
std::optional<double> okValue(const ResultRow& row, const std::string& metric) {
  if (!isFeasible(row)) return std::nullopt;
  const auto value = resultNumber(row, metric);
  if (!value || std::isnan(*value)) return std::nullopt;
  return value;
}

std::vector<const ResultRow*> matching(const RowSelector& selector,
                                       const std::vector<const ResultRow*>& rows) {
  std::vector<const ResultRow*> out;
  for (const ResultRow* row : rows) {
    if (row && selectorMatches(selector, *row)) out.push_back(row);
  }
  return out;
}

bool compareHolds(const std::string& relation, double a, double b, double tolerance) {
  if (std::isinf(a) || std::isinf(b)) return relation == "less" ? a < b : a > b;
  const double margin = tolerance * std::max(std::abs(a), std::abs(b));
  return relation == "less" ? a < b - margin : a > b + margin;
}

// Whether (a, b) is a pair under the predicate's pairing: the parameter on one row equals the
// metric of the other (relative 1e-9; a derived parameter is that metric written in round-trip
// form). No pairing: every pair is one.
bool paired(const ClaimPredicate& predicate, const ResultRow& a, const ResultRow& b) {
  if (!predicate.pair) return true;
  const RowPairing& pairing = *predicate.pair;
  const ResultRow& with_param = pairing.param_on_a ? a : b;
  const ResultRow& with_metric = pairing.param_on_a ? b : a;
  const auto params = parseParams(with_param.params);
  if (!params) return false;
  const auto it = params->find(pairing.param);
  if (it == params->end()) return false;
  const double* param = std::get_if<double>(&it->second);
  const auto metric = resultNumber(with_metric, pairing.metric);
  if (!param || !metric || !std::isfinite(*param) || !std::isfinite(*metric)) return false;
  return std::abs(*param - *metric) <= 1e-9 * std::max(std::abs(*param), std::abs(*metric));
}

PredicateResult evaluatePairs(const ClaimPredicate& predicate,
                              const std::vector<const ResultRow*>& rows) {
  const auto as = matching(predicate.a, rows);
  const auto bs = matching(predicate.b, rows);
  if (as.empty()) return {ClaimVerdict::kNotApplicable, "no row " + selectorText(predicate.a)};
  if (bs.empty()) return {ClaimVerdict::kNotApplicable, "no row " + selectorText(predicate.b)};
  std::vector<PairOutcome> outcomes;
  int skipped = 0;
  for (const ResultRow* a : as) {
    for (const ResultRow* b : bs) {
      if (a == b || !paired(predicate, *a, *b)) continue;
      const auto va = okValue(*a, predicate.metric);
      const auto vb = okValue(*b, predicate.metric);
      const bool ratio = predicate.kind == PredicateKind::kRatio;
      if (!va || !vb || (ratio && (!std::isfinite(*va) || !std::isfinite(*vb) || !(*vb > 0)))) {
        ++skipped;
        continue;
      }
      PairOutcome outcome;
      if (!ratio) {
        outcome.holds = compareHolds(predicate.relation, *va, *vb, predicate.tolerance);
        outcome.text =
            fmt::format("{}: {} {} {} {} {}", predicate.metric, rowText(*a), number(*va),
                        predicate.relation == "less" ? "<" : ">", rowText(*b), number(*vb));
      } else {
        const double r = *va / *vb;
        std::string op;
        if (predicate.relation == "at_least") {
          outcome.holds = r >= predicate.bound;
          op = ">= " + number(predicate.bound);
        } else if (predicate.relation == "at_most") {
          outcome.holds = r <= predicate.bound;
          op = "<= " + number(predicate.bound);
        } else {
          outcome.holds = std::abs(r - 1.0) <= predicate.bound;
          op = "within 1 ± " + number(predicate.bound);
        }
        outcome.text = fmt::format("{} ratio {} {} / {} {} = {} {}", predicate.metric, rowText(*a),
                                   number(*va), rowText(*b), number(*vb), number(r), op);
      }
      outcome.text += outcome.holds ? " (holds)" : " (fails)";
      outcomes.push_back(std::move(outcome));
    }
  }
  if (predicate.pair && outcomes.empty() && skipped == 0) {
    return {ClaimVerdict::kNotApplicable,
            fmt::format("{}: no row {} whose {} equals the {} of a row {}", predicate.metric,
                        selectorText(predicate.pair->param_on_a ? predicate.a : predicate.b),
                        predicate.pair->param, predicate.pair->metric,
                        selectorText(predicate.pair->param_on_a ? predicate.b : predicate.a))};
  }
  return conclude(std::move(outcomes), skipped, predicate.metric);
}

PredicateResult evaluateNearEnd(const ClaimPredicate& predicate,
                                const std::vector<const ResultRow*>& rows) {
  const auto as = matching(predicate.a, rows);
  if (as.empty()) return {ClaimVerdict::kNotApplicable, "no row " + selectorText(predicate.a)};
  std::vector<PairOutcome> outcomes;
  int skipped = 0;
  for (const ResultRow* a : as) {
    const auto t = okValue(*a, "max_curvature_t");
    // A path of k segments has t in [0, k]: k is known from the path (results.json), or is 1
    // when t <= 1 and the path was not read (results.csv) — then only one-curve rows count.
    const double segments = a->path.empty() ? 1.0 : static_cast<double>(a->path.segments.size());
    if (!t || !std::isfinite(*t) || *t < 0 || *t > segments) {
      ++skipped;
      continue;
    }
    const double end = segments;
    const double distance = std::min(*t, end - *t);
    PairOutcome outcome;
    outcome.holds = distance <= predicate.within;
    outcome.text = fmt::format("max_curvature_t: {} at t = {} of [0, {}], {} from an end {} {}",
                               rowText(*a), number(*t), number(end), number(distance),
                               outcome.holds ? "<=" : ">", number(predicate.within));
    outcome.text += outcome.holds ? " (holds)" : " (fails)";
    outcomes.push_back(std::move(outcome));
  }
  return conclude(std::move(outcomes), skipped, "max_curvature_t");
}

PredicateResult evaluateShapeSensitivity(const ClaimPredicate& predicate,
                                         const std::vector<const ResultRow*>& rows) {
  struct Setting {
    double ratio;
    const ResultRow* row;
    const ControlPoints* points;
  };
  std::vector<Setting> settings;
  for (const ResultRow* row : matching(predicate.a, rows)) {
    if (!isFeasible(*row) || row->path.segments.size() != 1) continue;
    const auto* bezier = std::get_if<BezierSegment>(&row->path.segments.front());
    const auto params = parseParams(row->params);
    if (!bezier || !params) continue;
    const auto w1 = params->find("w1"), w2 = params->find("w2");
    if (w1 == params->end() || w2 == params->end()) continue;
    const double* a = std::get_if<double>(&w1->second);
    const double* b = std::get_if<double>(&w2->second);
    if (!a || !b || !(*b > 0)) continue;
    settings.push_back({*a / *b, row, &bezier->curve.controlPoints()});
  }
  std::sort(settings.begin(), settings.end(),
            [](const Setting& x, const Setting& y) { return x.ratio < y.ratio; });
  settings.erase(std::unique(settings.begin(), settings.end(),
                             [](const Setting& x, const Setting& y) { return x.ratio == y.ratio; }),
                 settings.end());
  const std::string what = "control-point displacement per unit w1/w2";
  if (settings.size() < 3) {
    return {ClaimVerdict::kNotApplicable,
            fmt::format("{}: {} ok one-curve rows with distinct w1/w2 (w2 > 0), needs 3 (paths are "
                        "in results.json only)",
                        what, settings.size())};
  }
  for (const auto& setting : settings) {
    if (setting.points->rows() != settings.front().points->rows() ||
        setting.points->cols() != settings.front().points->cols()) {
      return {ClaimVerdict::kNotApplicable, what + ": control polygons of different sizes"};
    }
  }
  auto rate = [&](std::size_t i) {
    const double displacement =
        (*settings[i + 1].points - *settings[i].points).rowwise().norm().maxCoeff();
    return displacement / (settings[i + 1].ratio - settings[i].ratio);
  };
  const double low = rate(0), high = rate(settings.size() - 2);
  PredicateResult result;
  result.verdict = low < high ? ClaimVerdict::kHolds : ClaimVerdict::kFails;
  result.detail = fmt::format("{}: {} on w1/w2 in [{}, {}] {} {} on [{}, {}] ({})", what,
                              number(low), number(settings[0].ratio), number(settings[1].ratio),
                              low < high ? "<" : ">=", number(high),
                              number(settings[settings.size() - 2].ratio),
                              number(settings.back().ratio), low < high ? "holds" : "fails");
  return result;
}

// The predicate's number on an ok row: its metric column, or its numeric diagnostic.
std::optional<double> boundValue(const ClaimPredicate& predicate, const ResultRow& row) {
  if (predicate.diagnostic.empty()) return okValue(row, predicate.metric);
  if (!isFeasible(row)) return std::nullopt;
  const DiagnosticValue* value = row.diagnostics.find(predicate.diagnostic);
  if (!value) return std::nullopt;
  if (const auto* real = std::get_if<double>(value)) {
    if (std::isnan(*real)) return std::nullopt;
    return *real;
  }
  if (const auto* integer = std::get_if<std::int64_t>(value)) return static_cast<double>(*integer);
  return std::nullopt;
}

PredicateResult evaluateBound(const ClaimPredicate& predicate,
                              const std::vector<const ResultRow*>& rows) {
  const auto as = matching(predicate.a, rows);
  if (as.empty()) return {ClaimVerdict::kNotApplicable, "no row " + selectorText(predicate.a)};
  const std::string what = predicate.diagnostic.empty() ? predicate.metric : predicate.diagnostic;
  const bool at_least = predicate.relation == "at_least";
  std::vector<PairOutcome> outcomes;
  int skipped = 0;
  for (const ResultRow* a : as) {
    const auto value = boundValue(predicate, *a);
    if (!value) {
      ++skipped;
      continue;
    }
    PairOutcome outcome;
    outcome.holds = at_least ? *value >= predicate.bound : *value <= predicate.bound;
    const char* op = at_least ? (outcome.holds ? ">=" : "<") : (outcome.holds ? "<=" : ">");
    outcome.text = fmt::format("{}: {} (degree {}) {} {} {}", what, rowText(*a), a->degree,
                               number(*value), op, number(predicate.bound));
    outcome.text += outcome.holds ? " (holds)" : " (fails)";
    outcomes.push_back(std::move(outcome));
  }
  return conclude(std::move(outcomes), skipped, what);
}

}  // namespace

std::string_view claimVerdictName(ClaimVerdict verdict) {
  switch (verdict) {
    case ClaimVerdict::kHolds:
      return "holds";
    case ClaimVerdict::kFails:
      return "fails";
    case ClaimVerdict::kNotApplicable:
      return "not_applicable";
  }
  return "";
}

bool selectorMatches(const RowSelector& selector, const ResultRow& row) {
  if (std::find(selector.solvers.begin(), selector.solvers.end(), row.solver) ==
      selector.solvers.end()) {
    return false;
  }
  if (!selector.setting.empty() && row.setting != selector.setting) return false;
  if (selector.params.empty()) return true;
  const auto params = parseParams(row.params);
  if (!params) return false;
  for (const auto& [name, condition] : selector.params) {
    const auto it = params->find(name);
    if (it == params->end()) return false;
    const double* value = std::get_if<double>(&it->second);
    if (!value) return false;
    if (condition.equals && !(*value == *condition.equals)) return false;
    if (condition.above && !(*value > *condition.above)) return false;
    if (condition.below && !(*value < *condition.below)) return false;
  }
  return true;
}

ClaimEvaluation evaluateClaim(const ClaimDefinition& claim,
                              const std::vector<const ResultRow*>& rows) {
  ClaimEvaluation evaluation;
  if (!claim.needs.empty()) {
    evaluation.detail = "not evaluated: needs " + claim.needs;
    return evaluation;
  }
  bool any_not_applicable = false, any_fails = false;
  std::vector<std::string> clauses;
  for (const auto& predicate : claim.predicates) {
    PredicateResult result;
    switch (predicate.kind) {
      case PredicateKind::kMaximumNearEnd:
        result = evaluateNearEnd(predicate, rows);
        break;
      case PredicateKind::kShapeSensitivity:
        result = evaluateShapeSensitivity(predicate, rows);
        break;
      case PredicateKind::kBound:
        result = evaluateBound(predicate, rows);
        break;
      default:
        result = evaluatePairs(predicate, rows);
    }
    any_not_applicable |= result.verdict == ClaimVerdict::kNotApplicable;
    any_fails |= result.verdict == ClaimVerdict::kFails;
    clauses.push_back(result.detail);
  }
  evaluation.verdict = any_not_applicable ? ClaimVerdict::kNotApplicable
                       : any_fails        ? ClaimVerdict::kFails
                                          : ClaimVerdict::kHolds;
  evaluation.detail = fmt::format("{}", fmt::join(clauses, "; "));
  return evaluation;
}

std::string scenarioFamily(std::string_view scenario) {
  static const std::regex kGenerated("(.+)-s[0-9]+-[0-9]+");
  std::match_results<std::string_view::const_iterator> match;
  if (std::regex_match(scenario.begin(), scenario.end(), match, kGenerated)) {
    return match[1].str();
  }
  return "corpus";
}

}  // namespace smoothbench
