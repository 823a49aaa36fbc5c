#include "bench/results/result_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

using RowKey = std::tuple<std::string, std::optional<int>, std::string, std::string>;

RowKey keyOf(const ResultRow& row) {
  return {row.scenario, row.trial, row.solver, row.params};
}

bool isKeyColumn(std::string_view name) {
  return name == "scenario" || name == "trial" || name == "solver" || name == "params";
}

std::string text(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string();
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

bool contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The columns compared for a matched pair of rows with the same status.
std::vector<const ResultColumn*> comparedColumns(const ResultSet& a, const ResultSet& b,
                                                 const CompareOptions& options) {
  std::vector<const ResultColumn*> out;
  for (const auto& column : resultColumns()) {
    if (contains(a.missing_columns, column.name) || contains(b.missing_columns, column.name)) {
      continue;
    }
    if (options.all_columns) {
      if (isKeyColumn(column.name) || column.name == "status") continue;
      if (column.source == ColumnSource::kTiming) continue;
    } else if (!contains(kComparedMetrics, column.name)) {
      continue;
    }
    out.push_back(&column);
  }
  return out;
}

void compareColumn(const ResultColumn& column, const ResultRow& old_row, const ResultRow& new_row,
                   double tolerance, std::vector<ResultChange>& changes) {
  const std::string name(column.name);
  if (column.type == ColumnType::kText) {
    const std::string a = cellText(column.get(old_row)), b = cellText(column.get(new_row));
    if (!sameTextWithinTolerance(a, b, tolerance)) {
      changes.push_back(changeOf(old_row, name, a, b, "text changed", true));
    }
    return;
  }
  const auto a = resultNumber(old_row, column.name), b = resultNumber(new_row, column.name);
  if (const auto relative = relativeChange(a, b, tolerance)) {
    changes.push_back(changeOf(old_row, name, text(a), text(b), describeRelative(*relative), true));
  }
}

struct Token {
  bool is_number = false;
  std::string_view text;
  double value = 0.0;
};

bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

bool isDigit(std::string_view s, std::size_t i) {
  return i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]));
}

// Splits text into numbers (-?digits[.digits][e[+-]digits]; the minus only where it cannot be a
// hyphen inside a word) and single other characters.
std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    const bool minus = s[i] == '-' && isDigit(s, i + 1) && (i == 0 || !isWordChar(s[i - 1]));
    if (!isDigit(s, i) && !minus) {
      tokens.push_back({false, s.substr(i, 1), 0.0});
      ++i;
      continue;
    }
    std::size_t end = i + (minus ? 1 : 0);
    while (isDigit(s, end)) ++end;
    if (end < s.size() && s[end] == '.' && isDigit(s, end + 1)) {
      ++end;
      while (isDigit(s, end)) ++end;
    }
    if (end < s.size() && (s[end] == 'e' || s[end] == 'E')) {
      std::size_t exponent = end + 1;
      if (exponent < s.size() && (s[exponent] == '+' || s[exponent] == '-')) ++exponent;
      if (isDigit(s, exponent)) {
        end = exponent;
        while (isDigit(s, end)) ++end;
      }
    }
    Token token{true, s.substr(i, end - i), 0.0};
    std::from_chars(token.text.data(), token.text.data() + token.text.size(), token.value);
    tokens.push_back(token);
    i = end;
  }
  return tokens;
}

// Half a unit of the 4th significant digit of `value`.
double halfUnitOfFourthDigit(double value) {
  if (value == 0.0 || !std::isfinite(value)) return 0.0;
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(value))) - 3.0);
}

}  // namespace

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

bool sameTextWithinTolerance(std::string_view a, std::string_view b, double tolerance,
                             NumberText numbers) {
  if (a == b) return true;
  const auto left = tokenize(a), right = tokenize(b);
  if (left.size() != right.size()) return false;
  for (std::size_t i = 0; i < left.size(); ++i) {
    if (left[i].is_number != right[i].is_number) return false;
    if (!left[i].is_number) {
      if (left[i].text != right[i].text) return false;
      continue;
    }
    const double x = left[i].value, y = right[i].value;
    double allowed = std::max(tolerance * std::max(std::abs(x), std::abs(y)), kAbsoluteFloor);
    if (numbers == NumberText::kFourSignificantDigits) {
      allowed += halfUnitOfFourthDigit(x) + halfUnitOfFourthDigit(y);
    }
    if (!(std::abs(x - y) <= allowed)) return false;
  }
  return true;
}

bool Comparison::hasRegression() const {
  return std::any_of(changes.begin(), changes.end(),
                     [](const ResultChange& change) { return change.regression; });
}

namespace {

bool hasTimeInterval(const ResultRow& row) {
  return row.time_median_us && row.time_ci_low_us && row.time_ci_high_us;
}

// `row`'s median inside `other`'s interval.
bool medianInside(const ResultRow& row, const ResultRow& other) {
  return *other.time_ci_low_us <= *row.time_median_us &&
         *row.time_median_us <= *other.time_ci_high_us;
}

}  // namespace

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
  const auto columns = comparedColumns(old_results, new_results, options);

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
    if (options.all_columns || old_row.status == "ok") {
      for (const ResultColumn* column : columns) {
        compareColumn(*column, old_row, new_row, options.tolerance, comparison.changes);
      }
    }
    if (hasTimeInterval(old_row) && hasTimeInterval(new_row)) {
      ++comparison.rows_with_intervals;
      comparison.rows_with_intervals_agreeing +=
          medianInside(old_row, new_row) && medianInside(new_row, old_row) ? 1 : 0;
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
  if (comparison.rows_with_intervals > 0) {
    out += fmt::format(
        "timing: {} of {} rows timed with a 95% interval on both sides ({:.1f}%) have each "
        "median inside the other's interval\n",
        comparison.rows_with_intervals_agreeing, comparison.rows_with_intervals,
        100.0 * static_cast<double>(comparison.rows_with_intervals_agreeing) /
            static_cast<double>(comparison.rows_with_intervals));
  }
  out += "compared " + std::to_string(comparison.rows_compared) +
         " rows: " + std::to_string(comparison.changes.size()) + " change(s) beyond tolerance, " +
         std::to_string(regressions) + " regression(s)\n";
  return out;
}

}  // namespace smoothbench
