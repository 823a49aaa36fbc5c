#include "bench/results/result_compare.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "bench/results/results_io.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

using RowKey = std::tuple<std::string, std::string, std::string>;

RowKey keyOf(const ResultRow& row) {
  return {row.scenario, row.solver, row.params};
}

std::string text(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string();
}

// Relative size of the change from a to b, or empty when they count as equal.
std::optional<double> relativeChange(const std::optional<double>& a, const std::optional<double>& b,
                                     double tolerance) {
  if (!a && !b) return std::nullopt;
  if (!a || !b) return HUGE_VAL;
  if (std::isnan(*a) && std::isnan(*b)) return std::nullopt;
  if (*a == *b) return std::nullopt;  // also equal infinities
  if (std::isnan(*a) || std::isnan(*b) || std::isinf(*a) || std::isinf(*b)) return HUGE_VAL;
  const double difference = std::abs(*b - *a);
  const double scale = std::max(std::abs(*a), std::abs(*b));
  if (difference <= tolerance * scale || difference <= kAbsoluteFloor) return std::nullopt;
  return difference / scale;
}

std::string describeRelative(double relative) {
  if (std::isinf(relative)) return "appeared, disappeared or became non-finite";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "relative change %.3g", relative);
  return buffer;
}

ResultChange changeOf(const ResultRow& row, std::string what, std::string old_value,
                      std::string new_value, std::string detail, bool regression) {
  return {row.scenario,         row.solver,           row.params,        std::move(what),
          std::move(old_value), std::move(new_value), std::move(detail), regression};
}

}  // namespace

bool Comparison::hasRegression() const {
  return std::any_of(changes.begin(), changes.end(),
                     [](const ResultChange& change) { return change.regression; });
}

Comparison compareResults(const ResultSet& old_results, const ResultSet& new_results,
                          const CompareOptions& options) {
  Comparison comparison;
  const auto note = [&](const char* field, const std::string& a, const std::string& b) {
    if (a != b)
      comparison.notes.push_back(std::string(field) + " differs: '" + a + "' → '" + b + "'");
  };
  note("corpus_version", old_results.header.corpus_version, new_results.header.corpus_version);
  note("git_revision", old_results.header.git_revision, new_results.header.git_revision);
  note("build_type", old_results.header.build_type, new_results.header.build_type);
  note("compiler", old_results.header.compiler, new_results.header.compiler);
  note("cpu", old_results.header.cpu, new_results.header.cpu);

  std::map<RowKey, const ResultRow*> new_rows;
  for (const auto& row : new_results.rows) new_rows.emplace(keyOf(row), &row);
  std::map<RowKey, bool> matched;
  for (const auto& old_row : old_results.rows) {
    const auto it = new_rows.find(keyOf(old_row));
    if (it == new_rows.end()) {
      comparison.changes.push_back(
          changeOf(old_row, "row", old_row.status, "", "missing in NEW", true));
      continue;
    }
    matched[it->first] = true;
    ++comparison.rows_compared;
    const ResultRow& new_row = *it->second;
    if (old_row.status != new_row.status) {
      const bool regression = old_row.status == "ok";
      comparison.changes.push_back(
          changeOf(old_row, "status", old_row.status, new_row.status,
                   regression ? "no longer ok: " + new_row.message : "status changed", regression));
      continue;
    }
    if (old_row.status == "ok") {
      for (const auto& metric : kComparedMetrics) {
        const auto a = resultNumber(old_row, metric), b = resultNumber(new_row, metric);
        if (const auto relative = relativeChange(a, b, options.tolerance)) {
          comparison.changes.push_back(
              changeOf(old_row, metric, text(a), text(b), describeRelative(*relative), true));
        }
      }
    }
    if (options.time_tolerance && old_row.time_median_us && new_row.time_median_us) {
      const double a = *old_row.time_median_us, b = *new_row.time_median_us;
      const double factor = 1.0 + *options.time_tolerance;
      if (b > a * factor || b * factor < a) {
        char detail[64];
        std::snprintf(detail, sizeof(detail), "%s, x%.3g", b > a ? "slower" : "faster", b / a);
        comparison.changes.push_back(
            changeOf(old_row, "time_median_us", formatNumber(a), formatNumber(b), detail, b > a));
      }
    }
  }
  for (const auto& new_row : new_results.rows) {
    if (!matched.count(keyOf(new_row))) {
      comparison.changes.push_back(
          changeOf(new_row, "row", "", new_row.status, "new in NEW", false));
    }
  }
  return comparison;
}

std::string formatComparison(const Comparison& comparison) {
  std::string out;
  for (const auto& line : comparison.notes) out += "note: " + line + "\n";
  if (!comparison.changes.empty()) {
    const std::vector<std::string> titles = {"scenario", "solver", "params", "what",
                                             "old",      "new",    "change", "regression"};
    std::vector<std::vector<std::string>> cells;
    for (const auto& change : comparison.changes) {
      cells.push_back({change.scenario, change.solver, change.params, change.what, change.old_value,
                       change.new_value, change.detail, change.regression ? "REGRESSION" : ""});
    }
    std::vector<std::size_t> widths;
    for (const auto& title : titles) widths.push_back(title.size());
    for (const auto& row : cells) {
      for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
    }
    const auto line = [&](const std::vector<std::string>& row) {
      std::string text;
      for (std::size_t c = 0; c < row.size(); ++c) {
        text += row[c];
        if (c + 1 < row.size()) text += std::string(widths[c] - row[c].size() + 2, ' ');
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      return text + "\n";
    };
    out += line(titles);
    for (const auto& row : cells) out += line(row);
  }
  const auto regressions = std::count_if(comparison.changes.begin(), comparison.changes.end(),
                                         [](const ResultChange& c) { return c.regression; });
  out += "compared " + std::to_string(comparison.rows_compared) +
         " rows: " + std::to_string(comparison.changes.size()) + " change(s) beyond tolerance, " +
         std::to_string(regressions) + " regression(s)\n";
  return out;
}

}  // namespace smoothbench
