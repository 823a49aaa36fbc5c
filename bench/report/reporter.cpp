#include "bench/report/reporter.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench/io/atomic_write.hpp"
#include "bench/io/csv.hpp"
#include "bench/io/median.hpp"
#include "bench/report/section6_report.hpp"
#include "bench/report/claims_section.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

constexpr double kTieTolerance = 1e-6;

std::string cell(std::string text) {
  // Markdown table cells: no pipes, no line breaks.
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string csvNumber(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string();
}

std::string columnTitle(const std::string& column) {
  if (column == "max_curvature") return "κmax (1/m)";
  if (column == "length") return "length (m)";
  if (column == "time_median_us") return "time (µs, median)";
  if (column == "bending_energy") return "∫κ²ds (1/m)";
  if (column == "curvature_jumps") return "curvature jumps";
  return column;
}

// The paper's key for a column: its time is quoted in seconds under "time_s".
std::string paperKey(const std::string& column) {
  return column == "time_median_us" ? "time_s" : column;
}

std::string paperTitle(const std::string& column) {
  return column == "time_median_us" ? "paper time (s, Matlab)" : "paper";
}

std::optional<double> paperValue(const TableRowDefinition& row, const std::string& column) {
  const auto it = row.paper.find(paperKey(column));
  if (it == row.paper.end()) return std::nullopt;
  return it->second;
}

std::string fileStem(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

std::optional<double> ratio(const std::optional<double>& numerator,
                            const std::optional<double>& denominator) {
  if (!numerator || !denominator || !(*denominator > 0)) return std::nullopt;
  return *numerator / *denominator;
}

std::string formatRatio(const std::optional<double>& value) {
  return value ? formatReportNumber(value) + "×" : "—";
}

bool isOk(const ResultRow* row) {
  return row && row->status == "ok";
}

std::string statusText(const ResultRow* row) {
  if (!row) return "missing";
  return row->status;
}

// The result rows of a table for one scenario, in row order (nullptr where there is none).
std::vector<const ResultRow*> tableResults(const TableDefinition& table,
                                           const std::string& scenario,
                                           const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> out;
  for (const auto& row : table.rows) out.push_back(findRowResult(table, row, scenario, rows));
  return out;
}

std::vector<LabelledPath> okPaths(const TableDefinition& table,
                                  const std::vector<const ResultRow*>& results) {
  std::vector<LabelledPath> paths;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (!isOk(results[i]) || results[i]->path.empty()) continue;
    paths.push_back({table.rows[i].label, results[i]->path});
  }
  return paths;
}

struct Output {
  std::filesystem::path dir;
  std::vector<std::pair<std::filesystem::path, std::string>> files;  // relative path, content
  void add(const std::filesystem::path& relative, std::string content) {
    files.emplace_back(relative, std::move(content));
  }
};

void writeHeader(const RunHeader& h, std::string& md) {
  md += "# smoothbench report\n\n";
  md +=
      "Reproduces the comparisons of Cao et al., \"Smooth UAV Path Planning Based on "
      "Composite-Energy-Minimizing Bézier Curves\" (Mathematics 2025, 13, 2318) on this "
      "harness's corpus.\n\n";
  md += "## Run\n\n| field | value |\n|---|---|\n";
  const std::pair<const char*, const std::string*> fields[] = {
      {"tool version", &h.tool_version},
      {"git revision", &h.git_revision},
      {"build type", &h.build_type},
      {"compiler", &h.compiler},
      {"CPU", &h.cpu},
      {"date (UTC)", &h.date_utc},
      {"corpus version", &h.corpus_version},
      {"timing method", &h.timing_method},
      {"shard", &h.shard},
      {"command line", &h.command_line}};
  for (const auto& [name, value] : fields) {
    md += fmt::format("| {} | {} |\n", name, value->empty() ? "—" : cell(*value));
  }
  md += "\n";
}

void writeObjectives(std::string& md) {
  md += "## What each method minimizes\n\n";
  md +=
      "- **composite** (the paper's method): w1·E1 + w2·E2 (+ w3·E3, w4·E4), E_k = ∫0^1 "
      "|P^(k)(t)|² dt, over the movable control points; one linear solve.\n";
  md +=
      "- **exact-bending**: the exact bending energy ∫κ² ds over the same movable control "
      "points (iterative, NLopt).\n";
  md +=
      "- **exact-length**: the exact arc length L = ∫0^1 |P'(t)| dt over the same movable "
      "control points (iterative, Ipopt).\n";
  md +=
      "- **ph-quintic**: a Pythagorean-hodograph quintic through the end poses; in its "
      "default mode the free end speeds are optimized for least bending energy (iterative).\n";
  md +=
      "- **dubins**: the shortest path of bounded curvature 1/ρ (arcs and lines; curvature "
      "jumps at the joins).\n\n";
  md +=
      "The papers behind Tables 1 and 2 (refs [26] Celestini 2022 and [27] Bulut 2023) are "
      "not available here, so their exact objectives are unconfirmed: exact-bending and "
      "exact-length are this harness's reading of \"accurate bending energy\" and "
      "\"accurate arc length\".\n\n";
}

std::string speedupLine(const TableDefinition& table, const std::string& scenario,
                        const std::vector<ResultRow>& rows) {
  // Composite rows of this table vs every exact-bending / exact-length result on the scenario.
  std::string out;
  for (const auto& row : table.rows) {
    if (row.solver != "composite") continue;
    const ResultRow* composite = findRowResult(table, row, scenario, rows);
    if (!isOk(composite) || !composite->time_median_us) continue;
    for (const char* baseline : {"exact-bending", "exact-length"}) {
      for (const auto& other : rows) {
        if (other.scenario != scenario || other.solver != baseline || other.status != "ok") {
          continue;
        }
        const auto r = ratio(other.time_median_us, composite->time_median_us);
        if (!r) continue;
        out += fmt::format(
            "- composite ({}) is {} faster than {} ({}), median times {} µs vs "
            "{} µs, same run.\n",
            cell(composite->params), formatRatio(r), baseline,
            other.params.empty() ? "defaults" : cell(other.params),
            formatReportNumber(composite->time_median_us),
            formatReportNumber(other.time_median_us));
      }
    }
  }
  return out;
}

void writeTable(const TableDefinition& table, const ResultSet& results, Output& output,
                std::string& md) {
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";

  std::vector<std::string> csv_header = {"table",  "scenario", "row",    "solver",
                                         "params", "status",   "message"};
  for (const auto& column : table.columns) {
    csv_header.push_back(column);
    csv_header.push_back("paper_" + paperKey(column));
  }
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : table.scenarios) {
    const auto found = tableResults(table, scenario, results.rows);
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | params |";
    std::string rule = "|---|---|---|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} | {} |", columnTitle(column), paperTitle(column));
      rule += "---:|---:|";
    }
    md += " status |\n" + rule + "---|\n";
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      md += fmt::format("| {} | {} | {} |", cell(row.label), row.solver,
                        result ? cell(result->params) : "—");
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         statusText(result),
                                         result ? result->message : ""};
      for (const auto& column : table.columns) {
        std::optional<double> ours;
        if (isOk(result)) ours = resultNumber(*result, column);
        const auto paper = paperValue(row, column);
        md += fmt::format(" {} | {} |", formatReportNumber(ours), formatReportNumber(paper));
        fields.push_back(csvNumber(ours));
        fields.push_back(csvNumber(paper));
      }
      std::string status = statusText(result);
      if (result && !result->message.empty() && !isOk(result)) status += ": " + result->message;
      md += fmt::format(" {} |\n", cell(status));
      csv += csvLine(fields);
    }
    md += "\n";
    const std::string speedup = speedupLine(table, scenario, results.rows);
    if (!speedup.empty()) md += speedup + "\n";

    const auto paths = okPaths(table, found);
    if (!paths.empty()) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      output.add("figures/" + stem + "-paths.svg",
                 pathsFigure(table.id + ", " + scenario +
                                 ": paths, control polygons (dashed), "
                                 "curvature combs",
                             paths));
      output.add(
          "figures/" + stem + "-curvature.svg",
          curvatureProfileFigure(table.id + ", " + scenario + ": curvature profiles κ(s)", paths));
      md += fmt::format("![{0} paths](figures/{0}-paths.svg)\n\n", stem);
      md += fmt::format("![{0} curvature](figures/{0}-curvature.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  output.add(table.id + ".csv", csv);
}

std::optional<double> settingNumber(const ResultRow* row, const std::string& name) {
  if (!row) return std::nullopt;
  auto settings = parseParams(row->params);
  if (!settings) return std::nullopt;
  const auto it = settings->find(name);
  if (it == settings->end()) return std::nullopt;
  if (const auto* number = std::get_if<double>(&it->second)) return *number;
  return std::nullopt;
}

void writeSweep(const TableDefinition& table, const ResultSet& results, Output& output,
                std::string& md) {
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";
  std::vector<std::string> csv_header = {"table",  "scenario", "row", "solver", "params",
                                         "status", "message",  "w1",  "w2"};
  for (const auto& column : table.columns) csv_header.push_back(column);
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : table.scenarios) {
    const auto found = tableResults(table, scenario, results.rows);
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | w1 | w2 |";
    std::string rule = "|---|---|---:|---:|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} |", columnTitle(column));
      rule += "---:|";
    }
    md += " status |\n" + rule + "---|\n";
    std::vector<TradeoffPoint> sweep, others;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      const bool composite = row.solver == "composite";
      const auto w1 = composite ? settingNumber(result, "w1") : std::nullopt;
      const auto w2 = composite ? settingNumber(result, "w2") : std::nullopt;
      md += fmt::format("| {} | {} | {} | {} |", cell(row.label), row.solver,
                        formatReportNumber(w1), formatReportNumber(w2));
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         statusText(result),
                                         result ? result->message : "",
                                         csvNumber(w1),
                                         csvNumber(w2)};
      for (const auto& column : table.columns) {
        std::optional<double> ours;
        if (isOk(result)) ours = resultNumber(*result, column);
        md += fmt::format(" {} |", formatReportNumber(ours));
        fields.push_back(csvNumber(ours));
      }
      md += fmt::format(" {} |\n", cell(statusText(result)));
      csv += csvLine(fields);
      const auto length = isOk(result) ? resultNumber(*result, "length") : std::nullopt;
      const auto max_curvature =
          isOk(result) ? resultNumber(*result, "max_curvature") : std::nullopt;
      if (length && max_curvature) {
        (composite ? sweep : others).push_back({row.label, *max_curvature, *length});
      }
    }
    md += "\n";
    if (!sweep.empty() || !others.empty()) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      output.add(
          "figures/" + stem + "-tradeoff.svg",
          tradeoffFigure(scenario + ": length vs max curvature across weights", sweep, others));
      md += fmt::format("![{0} trade-off](figures/{0}-tradeoff.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  output.add(table.id + ".csv", csv);
}

enum class Outcome { kWin, kLoss, kTie, kBothFailed };

Outcome compare(const ResultRow& composite, const ResultRow& baseline, std::string_view metric) {
  const auto a = composite.status == "ok" ? resultNumber(composite, metric) : std::nullopt;
  const auto b = baseline.status == "ok" ? resultNumber(baseline, metric) : std::nullopt;
  if (!a && !b) return Outcome::kBothFailed;
  if (!a) return Outcome::kLoss;
  if (!b) return Outcome::kWin;
  const double tolerance = kTieTolerance * std::max({1.0, std::abs(*a), std::abs(*b)});
  if (*a < *b - tolerance) return Outcome::kWin;
  if (*a > *b + tolerance) return Outcome::kLoss;
  return Outcome::kTie;
}

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kWin:
      return "win";
    case Outcome::kLoss:
      return "loss";
    case Outcome::kTie:
      return "tie";
    case Outcome::kBothFailed:
      return "both_failed";
  }
  return "";
}

struct PairTally {
  int pairs = 0;
  int composite_failed = 0;
  int baseline_failed = 0;
  std::map<Outcome, int> length, curvature;
  std::vector<double> time_ratios;
  void add(const ResultRow& composite, const ResultRow& baseline, Outcome l, Outcome k) {
    ++pairs;
    if (composite.status != "ok") ++composite_failed;
    if (baseline.status != "ok") ++baseline_failed;
    ++length[l];
    ++curvature[k];
    if (composite.status == "ok" && baseline.status == "ok") {
      if (auto r = ratio(baseline.time_median_us, composite.time_median_us)) {
        time_ratios.push_back(*r);
      }
    }
  }
};

std::string tallyText(const std::map<Outcome, int>& counts) {
  auto get = [&](Outcome o) {
    const auto it = counts.find(o);
    return it == counts.end() ? 0 : it->second;
  };
  return fmt::format("{} / {} / {}", get(Outcome::kWin), get(Outcome::kLoss), get(Outcome::kTie));
}

void writePaired(const ResultSet& results, Output& output, std::string& md) {
  md += "## Paired comparison over the corpus\n\n";
  md +=
      "On each scenario every composite result is paired with every result of each other "
      "solver. W / L / T = composite shorter (or lower κmax) / longer (higher) / equal within "
      "a relative 1e-6. Failures are counted, not dropped: only the composite failed = loss, "
      "only the baseline failed = win. Time ratio = baseline median time / composite median "
      "time (both ok, same run).\n\n";
  // Unique result rows by (scenario, solver, params), first occurrence kept, input order.
  std::vector<const ResultRow*> unique;
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  for (const auto& row : results.rows) {
    if (seen.insert({row.scenario, row.solver, row.params}).second) unique.push_back(&row);
  }
  std::vector<std::string> scenarios, baselines;
  for (const auto* row : unique) {
    if (std::find(scenarios.begin(), scenarios.end(), row->scenario) == scenarios.end()) {
      scenarios.push_back(row->scenario);
    }
    if (row->solver != "composite" &&
        std::find(baselines.begin(), baselines.end(), row->solver) == baselines.end()) {
      baselines.push_back(row->solver);
    }
  }
  std::sort(scenarios.begin(), scenarios.end());

  std::string csv =
      csvLine({"scenario", "baseline", "baseline_params", "composite_params", "composite_status",
               "baseline_status", "composite_length", "baseline_length", "length_outcome",
               "composite_max_curvature", "baseline_max_curvature", "curvature_outcome",
               "composite_time_median_us", "baseline_time_median_us", "time_ratio"});
  std::map<std::string, PairTally> overall;
  std::vector<std::tuple<std::string, std::string, PairTally>> per_scenario;
  for (const auto& scenario : scenarios) {
    for (const auto& baseline : baselines) {
      PairTally tally;
      for (const auto* composite : unique) {
        if (composite->scenario != scenario || composite->solver != "composite") continue;
        for (const auto* other : unique) {
          if (other->scenario != scenario || other->solver != baseline) continue;
          const Outcome l = compare(*composite, *other, "length");
          const Outcome k = compare(*composite, *other, "max_curvature");
          tally.add(*composite, *other, l, k);
          overall[baseline].add(*composite, *other, l, k);
          const bool both_ok = composite->status == "ok" && other->status == "ok";
          csv += csvLine(
              {scenario, baseline, other->params, composite->params, composite->status,
               other->status, csvNumber(resultNumber(*composite, "length")),
               csvNumber(resultNumber(*other, "length")), outcomeName(l),
               csvNumber(resultNumber(*composite, "max_curvature")),
               csvNumber(resultNumber(*other, "max_curvature")), outcomeName(k),
               csvNumber(composite->time_median_us), csvNumber(other->time_median_us),
               both_ok ? csvNumber(ratio(other->time_median_us, composite->time_median_us)) : ""});
        }
      }
      if (tally.pairs) per_scenario.emplace_back(scenario, baseline, std::move(tally));
    }
  }
  output.add("paired.csv", csv);

  const std::string head =
      "| pairs | length W / L / T | κmax W / L / T | composite failed | baseline failed | "
      "median time ratio |\n";
  md += "Summary by baseline:\n\n| baseline " + head + "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& baseline : baselines) {
    const auto it = overall.find(baseline);
    if (it == overall.end()) continue;
    const PairTally& t = it->second;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", baseline, t.pairs,
                      tallyText(t.length), tallyText(t.curvature), t.composite_failed,
                      t.baseline_failed, formatRatio(median(t.time_ratios)));
  }
  md += "\n";
  constexpr std::size_t kMaxLines = 200;
  md += "Per scenario";
  if (per_scenario.size() > kMaxLines) {
    md += fmt::format(" (first {} of {} lines; all pairs in paired.csv)", kMaxLines,
                      per_scenario.size());
  }
  md += ":\n\n| scenario | baseline " + head + "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < per_scenario.size() && i < kMaxLines; ++i) {
    const auto& [scenario, baseline, t] = per_scenario[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", scenario, baseline, t.pairs,
                      tallyText(t.length), tallyText(t.curvature), t.composite_failed,
                      t.baseline_failed, formatRatio(median(t.time_ratios)));
  }
  md += "\nCSV: [paired.csv](paired.csv)\n\n";
}

void writeFailures(const ResultSet& results, Output& output, std::string& md) {
  md += "## Failure rows\n\n";
  std::string csv = csvLine({"scenario", "solver", "params", "setting", "status", "message"});
  std::string table;
  int count = 0;
  for (const auto& row : results.rows) {
    if (row.status == "ok") continue;
    ++count;
    table += fmt::format("| {} | {} | {} | {} | {} |\n", cell(row.scenario), cell(row.solver),
                         cell(row.params), cell(row.status), cell(row.message));
    csv += csvLine({row.scenario, row.solver, row.params, row.setting, row.status, row.message});
  }
  if (count == 0) {
    md += "None: every solve returned status ok.\n\n";
  } else {
    md += fmt::format("{} of {} result rows are failures.\n\n", count, results.rows.size());
    md +=
        "| scenario | solver | params | status | message |\n|---|---|---|---|---|\n" + table + "\n";
  }
  md += "CSV: [failures.csv](failures.csv)\n";
  output.add("failures.csv", csv);
}

}  // namespace

std::string formatReportNumber(const std::optional<double>& value) {
  const double number = value.value_or(std::nan(""));
  if (!std::isfinite(number)) return "—";
  return fmt::format("{:.4g}", number);
}

Status writeReport(const ResultSet& results, const std::vector<TableDefinition>& tables,
                   const std::filesystem::path& out_dir,
                   const std::vector<ClaimDefinition>& claims) {
  Output output;
  std::string md;
  writeHeader(results.header, md);
  writeObjectives(md);
  md += "## Tables 1–4 of the paper, mirrored\n\n";
  md +=
      "Our numbers come from this run; the paper's are quoted beside them. The paper gives no "
      "coordinates for its examples, so its scenarios are recreated (data/README.md, \"Paper "
      "corpus\"): expect the same ballpark, not the same digits. The paper's times are seconds "
      "in Matlab; ours are microseconds of compiled code.\n\n";
  for (const auto& table : tables) {
    if (table.kind == "table") writeTable(table, results, output, md);
  }
  writePaired(results, output, md);
  md += "## Weight sweep\n\n";
  bool any_sweep = false;
  for (const auto& table : tables) {
    if (table.kind == "sweep") {
      writeSweep(table, results, output, md);
      any_sweep = true;
    }
  }
  if (!any_sweep) md += "No sweep table was defined.\n\n";
  writeSection6Report(results.rows, output.files, md);
  const ClaimsSection claims_section = claimsSection(claims, results.rows);
  md += claims_section.markdown;
  for (const auto& [name, content] : claims_section.files) output.add(name, content);
  writeFailures(results, output, md);

  for (const auto& [relative, content] : output.files) {
    if (auto status = writeFileAtomically(out_dir / relative, content); !status) return status;
  }
  return writeFileAtomically(out_dir / "report.md", md);
}

}  // namespace smoothbench
